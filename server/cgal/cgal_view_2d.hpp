#pragma once
// CgalView2D: the 2D edge swap's view straight over a CgalMesh2's Constrained_triangulation_2,
// in place (the native linkage on CGAL's database; see cgal_mesh_2.hpp).
//
//   an edge     a vertex pair (rising by address) with a hint, a face that held it when the
//               key was made, checked before use (CGAL stores no edges and reuses a deleted
//               face's memory)
//   its cells   the faces of the mesh on its two sides (region != 0); any other is "no cell"
//   classified  constrained: on a model edge (dim 1, never swapped); free: inside a region
#include <array>
#include <cstddef>
#include <functional>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "cgal_mesh_2.hpp"
#include "support/huge_pages.hpp"

namespace meshswap::cgal {

class CgalView2D {
  using Tr = Triangulation2;

 public:
  using Vertex = Tr::Vertex_handle;
  using Cell = Tr::Face_handle;
  struct Edge {
    std::array<Vertex, 2> v;  // rising by address
    Cell hint;                // checked before use: never trusted to be live
    bool operator==(const Edge& o) const { return v == o.v; }
  };

  /// NamesEdgesByVertices (edge_swap_view.hpp): an edge's key is its vertices.
  static constexpr bool kEdgesAreVertexPairs = true;

  explicit CgalView2D(Tr& ct) : ct_(ct) {}

  /// Each edge of the mesh's faces once: from its face of lower address, or its one face.
  swap::LargeVector<Edge> edges_in_scope() const {
    swap::LargeVector<Edge> out;
    for (auto it = ct_.finite_faces_begin(); it != ct_.finite_faces_end(); ++it) {
      const Cell f = it;
      if (!in_mesh(f)) continue;
      for (int i = 0; i < 3; ++i) {
        const Cell n = f->neighbor(i);
        if (!in_mesh(n) || &*f < &*n) out.push_back(edge_of(f, i));
      }
    }
    return out;
  }
  bool in_scope(const Edge&) const { return true; }
  bool is_live(const Edge& e) const { return find(e).has_value(); }
  std::array<Cell, 2> edge_cells(const Edge& e) const {
    const auto at = find(e);
    if (!at) return {Cell(), Cell()};
    const Cell n = at->first->neighbor(at->second);
    return {in_mesh(at->first) ? at->first : Cell(), in_mesh(n) ? n : Cell()};
  }
  bool is_cell(Cell c) const { return c != Cell(); }
  /// Counter-clockwise (CGAL's order); edge i opposite vertex i.
  std::array<Vertex, 3> cell_vertices(Cell c) const { return {c->vertex(0), c->vertex(1), c->vertex(2)}; }
  std::array<Edge, 3> cell_edges(Cell c) const { return {edge_of(c, 0), edge_of(c, 1), edge_of(c, 2)}; }
  std::array<double, 3> coords(Vertex v) const { return {v->point().x(), v->point().y(), 0.0}; }
  std::uint32_t input_order(Vertex v) const { return v->info(); }
  int edge_model_dim(const Edge& e) const {
    const auto at = find(e);
    return at && at->first->is_constrained(at->second) ? 1 : 2;
  }
  long long cell_region(Cell c) const { return c->info().region; }

  /// old_cells: the two faces of a free edge, of one region; new_cells: the two faces of the
  /// other diagonal (counter-clockwise). The outer edges keep their constraint and model.
  std::vector<Cell> replace_cells(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 3>> new_cells);

 private:
  bool in_mesh(Cell f) const { return f->info().region != 0; }
  static Edge edge_of(Cell f, int i) {
    Vertex a = f->vertex(Tr::ccw(i)), b = f->vertex(Tr::cw(i));
    if (&*b < &*a) std::swap(a, b);
    return {{a, b}, f};
  }
  /// The index of f's vertex not on e, or -1 when f does not hold e.
  static int index_missing(Cell f, const Edge& e) {
    int missing = -1;
    for (int k = 0; k < 3; ++k) {
      const Vertex x = f->vertex(k);
      if (x == e.v[0] || x == e.v[1]) continue;
      if (missing >= 0) return -1;
      missing = k;
    }
    return missing;
  }
  /// The edge as (face, index): at the hint while it is a live face holding it, else among
  /// the faces around its first vertex; nothing when it is no edge.
  std::optional<std::pair<Cell, int>> find(const Edge& e) const {
    if (e.hint != Cell() && ct_.tds().faces().is_used(e.hint)) {
      if (const int i = index_missing(e.hint, e); i >= 0) return std::pair{e.hint, i};
    }
    auto f = ct_.incident_faces(e.v[0]), done = f;
    do {
      if (const int i = index_missing(f, e); i >= 0) return std::pair{Cell(f), i};
    } while (++f != done);
    return std::nullopt;
  }

  Tr& ct_;
};

}  // namespace meshswap::cgal

template <>
struct std::hash<meshswap::cgal::CgalView2D::Edge> {
  std::size_t operator()(const meshswap::cgal::CgalView2D::Edge& e) const {
    const std::uint64_t h = (reinterpret_cast<std::uintptr_t>(&*e.v[0]) * 0x9E3779B97F4A7C15ull) ^
                            reinterpret_cast<std::uintptr_t>(&*e.v[1]);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};
