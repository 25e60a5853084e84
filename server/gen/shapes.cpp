#include "gen/shapes.hpp"

#include <algorithm>
#include <unordered_map>
#include <string>
#include <vector>

#include "io/mesh_io.hpp"

namespace meshswap::gen {
namespace {

// Mesh sizes for about 4,300 and 14,500 triangles: first from count = area / (h^2 sqrt(3) / 4)
// (equilateral triangles of side h), then tuned on gmsh 4.8.4's counts.
constexpr double kHoleSize = 0.0425;
constexpr double kCircleSize = 0.0225;

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}

// Directs every facet (a, b) as it occurs in the first triangle that has it, a -> b
// counter-clockwise, so that triangle is on its left.
void direct_facets(io::MeshData& out) {
  std::unordered_map<std::uint64_t, std::size_t> facet_of;
  for (std::size_t f = 0; f < out.facet_count(); ++f) facet_of.emplace(edge_key(out.facets[2 * f], out.facets[2 * f + 1]), f);
  std::vector<bool> directed(out.facet_count(), false);
  for (std::size_t k = 0; k < out.cells.size(); k += 3) {
    for (std::size_t j = 0; j < 3; ++j) {
      const std::uint32_t a = out.cells[k + j], b = out.cells[k + (j + 1) % 3];
      const auto it = facet_of.find(edge_key(a, b));
      if (it == facet_of.end() || directed[it->second]) continue;
      out.facets[2 * it->second] = a;
      out.facets[2 * it->second + 1] = b;
      directed[it->second] = true;
    }
  }
}

io::MeshData mesh_2d(const std::string& name, io::GmshShape shape) {
  io::MeshData mesh = io::mesh_gmsh_shape(shape, name + " mesh (gmsh)");
  direct_facets(mesh);
  return mesh;
}

}  // namespace

io::MeshData hole_mesh(std::uint64_t seed) {
  return mesh_2d("hole", {io::GmshShape::Kind::square_minus_disk, kHoleHalfSide, kHoleRadius, kHoleSize, seed});
}

io::MeshData circle_mesh(std::uint64_t seed) {
  return mesh_2d("circle", {io::GmshShape::Kind::disk, 0, kCircleRadius, kCircleSize, seed});
}

}  // namespace meshswap::gen
