#include "io/cell_geometry.hpp"

#include <utility>

#include "geometry/predicates.hpp"

namespace meshswap::io::detail {

int cell_orientation(const MeshData& mesh, std::size_t cell) {
  const auto stride = static_cast<std::size_t>(mesh.dim + 1);
  const std::uint32_t* v = &mesh.cells[cell * stride];
  auto p = [&](int k) { return &mesh.xyz[3 * static_cast<std::size_t>(v[k])]; };
  if (mesh.dim == 2) return geom::orient2d(p(0), p(1), p(2));
  return geom::orient3d(p(0), p(1), p(2), p(3));
}

void flip_cell(MeshData& mesh, std::size_t cell) {
  const auto stride = static_cast<std::size_t>(mesh.dim + 1);
  std::swap(mesh.cells[cell * stride + stride - 2], mesh.cells[cell * stride + stride - 1]);
}

}  // namespace meshswap::io::detail
