// own_mesh_delaunay: meshswap's 2D swap on a triangle mesh kept in this program's own arrays,
// through the view concept of swap2d/edge_swap_view.hpp (no database of meshswap's). The mesh:
// 16 points on an ellipse, triangulated as a fan from point 0 (poor: long thin triangles);
// after the Delaunay swap every interior edge must be locally Delaunay, checked here with a
// determinant of our own. Exit code 0 only then.
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "swap2d/edge_swap_view.hpp"
#include "swap2d/edge_swapper.hpp"

namespace {

/// Triangles with their edges, an edge per sorted vertex pair; nothing is ever reused, so a
/// deleted edge's id stays dead.
class OwnMesh {
 public:
  using Edge = int;
  using Cell = int;
  using Vertex = int;

  OwnMesh(std::vector<std::array<double, 3>> points, const std::vector<std::array<int, 3>>& triangles)
      : points_(std::move(points)) {
    for (const auto& t : triangles) add_cell(t);
  }

  meshswap::swap::LargeVector<Edge> edges_in_scope() {
    meshswap::swap::LargeVector<Edge> out;
    for (Edge e = 0; e < static_cast<Edge>(edges_.size()); ++e)
      if (edges_[e].live) out.push_back(e);
    return out;
  }
  bool in_scope(Edge) const { return true; }
  bool is_live(Edge e) const { return edges_[e].live; }
  std::array<Cell, 2> edge_cells(Edge e) const { return edges_[e].cells; }
  bool is_cell(Cell c) const { return c >= 0; }
  std::array<Vertex, 3> cell_vertices(Cell c) const { return cells_[c].vertices; }
  std::array<Edge, 3> cell_edges(Cell c) const { return cells_[c].edges; }
  std::array<double, 3> coords(Vertex v) const { return points_[v]; }
  std::uint32_t input_order(Vertex v) const { return static_cast<std::uint32_t>(v); }
  int edge_model_dim(Edge e) const { return is_cell(edges_[e].cells[0]) && is_cell(edges_[e].cells[1]) ? 2 : 1; }
  long long cell_region(Cell) const { return 1; }

  std::vector<Cell> replace_cells(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 3>> made) {
    for (const Cell c : old_cells) remove_cell(c);
    std::vector<Cell> out;
    for (const auto& t : made) out.push_back(add_cell(t));
    return out;
  }

  std::vector<std::array<int, 3>> live_triangles() const {
    std::vector<std::array<int, 3>> out;
    for (const auto& c : cells_)
      if (c.live) out.push_back(c.vertices);
    return out;
  }
  const std::vector<std::array<double, 3>>& points() const { return points_; }

 private:
  struct EdgeRecord {
    std::array<Cell, 2> cells{-1, -1};
    bool live = true;
  };
  struct CellRecord {
    std::array<Vertex, 3> vertices;
    std::array<Edge, 3> edges;  // edge i opposite vertex i
    bool live = true;
  };

  Edge edge_of(Vertex a, Vertex b) {
    const auto key = std::minmax(a, b);
    const auto it = edge_ids_.find(key);
    if (it != edge_ids_.end() && edges_[it->second].live) return it->second;
    edges_.push_back({});
    return edge_ids_[key] = static_cast<Edge>(edges_.size() - 1);
  }

  Cell add_cell(const std::array<Vertex, 3>& v) {
    const Cell c = static_cast<Cell>(cells_.size());
    CellRecord record{v, {edge_of(v[1], v[2]), edge_of(v[2], v[0]), edge_of(v[0], v[1])}, true};
    for (const Edge e : record.edges) (edges_[e].cells[0] < 0 ? edges_[e].cells[0] : edges_[e].cells[1]) = c;
    cells_.push_back(record);
    return c;
  }

  void remove_cell(Cell c) {
    cells_[c].live = false;
    for (const Edge e : cells_[c].edges) {
      auto& cells = edges_[e].cells;
      if (cells[0] == c) cells[0] = cells[1];
      cells[1] = -1;
      if (cells[0] < 0) edges_[e].live = false;  // an edge left without a cell is deleted
    }
  }

  std::vector<std::array<double, 3>> points_;
  std::vector<EdgeRecord> edges_;
  std::vector<CellRecord> cells_;
  std::map<std::pair<int, int>, Edge> edge_ids_;
};

static_assert(meshswap::swap::EdgeSwapView2D<OwnMesh>);

/// > 0 when d lies strictly inside the circle through a, b, c (counter-clockwise).
long double in_circle(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                      const std::array<double, 3>& d) {
  const auto row = [&](const std::array<double, 3>& p) {
    const long double x = static_cast<long double>(p[0]) - d[0], y = static_cast<long double>(p[1]) - d[1];
    return std::array<long double, 3>{x, y, x * x + y * y};
  };
  const auto A = row(a), B = row(b), C = row(c);
  return A[0] * (B[1] * C[2] - B[2] * C[1]) - A[1] * (B[0] * C[2] - B[2] * C[0]) + A[2] * (B[0] * C[1] - B[1] * C[0]);
}

}  // namespace

int main() {
  constexpr int n = 16;
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    points.push_back({std::cos(t), 0.6 * std::sin(t), 0});
  }
  std::vector<std::array<int, 3>> fan;
  for (int i = 1; i + 1 < n; ++i) fan.push_back({0, i, i + 1});
  OwnMesh mesh(points, fan);

  meshswap::swap::EdgeSwapper2D<OwnMesh> swapper(mesh, {meshswap::swap::Criterion::delaunay, nullptr}, true);
  const auto result = swapper.swap_all();

  // Every interior edge locally Delaunay: the far vertex of each neighbour not strictly inside.
  const auto triangles = mesh.live_triangles();
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> sides;  // edge -> (triangle, far vertex)
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
    for (int i = 0; i < 3; ++i)
      sides[std::minmax(triangles[t][(i + 1) % 3], triangles[t][(i + 2) % 3])].push_back({t, triangles[t][i]});
  int interior = 0, bad = 0;
  for (const auto& [edge, on] : sides) {
    if (on.size() != 2) continue;
    ++interior;
    const auto& t = triangles[on[0].first];
    if (in_circle(points[t[0]], points[t[1]], points[t[2]], points[on[1].second]) > 1e-12L) ++bad;
  }
  std::cout << "swaps " << result.swaps << ", triangles " << triangles.size() << ", interior edges " << interior
            << ", not locally Delaunay " << bad << "\n";
  return result.swaps > 0 && triangles.size() == fan.size() && bad == 0 ? 0 : 1;
}
