#include "gen/random_cube.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <stdexcept>
#include <string>
#include <utility>

#include "gen/cube_model.hpp"
#include "gen/insertion_order.hpp"
#include "gen/random_points.hpp"
#include "gen/tet_split_mesh.hpp"

namespace meshswap::gen {
namespace {

constexpr std::size_t kMaxCubePoints = ((std::size_t{TetSplitMesh::kNone} - 3) / 4 - 6) / 3;

void insert_points(TetSplitMesh& mesh, RandomPoints& source, std::size_t count) {
  for (std::size_t missing = count; missing > 0;) {
    std::vector<double> xyz;
    source.draw(missing, xyz);
    missing = 0;
    for (const std::uint32_t i : brio_order(xyz)) {
      const TetSplitMesh::Insertion result = mesh.insert(&xyz[3 * i]);
      assert(result != TetSplitMesh::Insertion::outside);  // points are inside the cube
      if (result != TetSplitMesh::Insertion::inserted) ++missing;
    }
  }
}

// The boundary faces (no neighbour), outward, each on the model face that holds it. Inserted
// points are strictly inside the cube, so these are Kuhn's 12 triangles, on corners only.
void add_boundary(const TetSplitMesh& mesh, io::MeshData& out) {
  std::vector<std::pair<io::ModelRef, std::array<std::uint32_t, 3>>> faces;
  for (const std::uint32_t f : mesh.boundary_faces()) {
    std::array<std::uint32_t, 3> tri{};
    for (unsigned k = 0; k < 3; ++k) tri[k] = mesh.vertex(f >> 2, cube::kOutwardFace[f & 3][k]);
    faces.emplace_back(cube::face_of(tri), tri);
  }
  std::sort(faces.begin(), faces.end());
  for (const auto& [ref, tri] : faces) {
    out.facets.insert(out.facets.end(), tri.begin(), tri.end());
    out.facet_class.push_back(ref);
  }
}

void add_lower(io::MeshData& out) {
  io::LowerElements lines{1, {}, {}}, points{0, {}, {}};
  for (int e = 0; e < cube::kEdges; ++e) {
    const auto ends = cube::edge_corners(e);
    lines.vertices.insert(lines.vertices.end(), ends.begin(), ends.end());
    lines.classes.push_back({1, e + 1});
  }
  for (int c = 0; c < cube::kCorners; ++c) {
    points.vertices.push_back(static_cast<std::uint32_t>(c));
    points.classes.push_back({0, c + 1});
  }
  out.lower = {std::move(points), std::move(lines)};
}

io::MeshData to_mesh_data(TetSplitMesh mesh) {
  io::MeshData out;
  out.dim = 3;
  add_boundary(mesh, out);
  TetSplitMesh::Arrays a = std::move(mesh).release();
  out.vertex_class.assign(a.xyz.size() / 3, cube::kRegion);
  for (int c = 0; c < cube::kCorners; ++c) out.vertex_class[static_cast<std::size_t>(c)] = {0, c + 1};
  out.xyz.assign(a.xyz.begin(), a.xyz.end());
  out.cell_class.assign(a.tets.size() / 4, cube::kRegion);
  out.cells = std::move(a.tets);
  add_lower(out);
  out.model = cube::model();
  out.physicals = cube::physicals();
  return out;
}

}  // namespace

io::MeshData random_cube(std::size_t points, std::uint64_t seed) {
  if (points > kMaxCubePoints) {
    throw std::invalid_argument("random_cube: " + std::to_string(points) +
                                " points is more than the " + std::to_string(kMaxCubePoints) +
                                " that 32-bit indices allow");
  }
  TetSplitMesh mesh(cube::corner_xyz(), cube::kuhn_tets(), seed);
  mesh.reserve(cube::kCorners + points, 6 + 3 * points);
  RandomPoints source(seed);
  insert_points(mesh, source, points);
  return to_mesh_data(std::move(mesh));
}

}  // namespace meshswap::gen
