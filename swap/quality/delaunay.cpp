#include "quality/delaunay.hpp"

#include "geometry/predicates.hpp"
#include "quality/flat_mesh.hpp"

namespace meshswap::quality {
namespace {

// +1 if q is strictly inside the circumball of the cell, -1 strictly outside, 0 on its
// boundary or when the cell is flat. Correct for either orientation of the cell.
int in_circumball(int dim, const double* xyz, const std::uint32_t* cell, const double* q) {
  const double* p[4] = {};
  for (int i = 0; i <= dim; ++i) p[i] = xyz + 3 * std::size_t{cell[i]};
  if (dim == 2) return geom::orient2d(p[0], p[1], p[2]) * geom::incircle(p[0], p[1], p[2], q);
  return geom::orient3d(p[0], p[1], p[2], p[3]) * geom::insphere(p[0], p[1], p[2], p[3], q);
}

}  // namespace

bool is_locally_delaunay(int dim, std::span<const double> xyz,
                         const std::vector<std::uint32_t>& cells, const InteriorFacet& facet) {
  const auto per_cell = static_cast<FacetId>(dim + 1);
  const std::uint32_t* cell[2];
  const double* opposite[2];
  for (int k = 0; k < 2; ++k) {
    cell[k] = &cells[facet.side[k] / per_cell * per_cell];
    opposite[k] = &xyz[3 * std::size_t{cells[facet.side[k]]}];
  }
  int side = in_circumball(dim, xyz.data(), cell[0], opposite[1]);
  if (side == 0) side = in_circumball(dim, xyz.data(), cell[1], opposite[0]);
  return side <= 0;
}

std::size_t count_non_delaunay_facets(int dim, std::span<const double> xyz,
                                      const std::vector<std::uint32_t>& cells) {
  check_coordinates(xyz);  // for_each_interior_facet checks the cells
  std::size_t count = 0;
  for_each_interior_facet(dim, vertex_count(xyz), cells, [&](const InteriorFacet& f) {
    count += !is_locally_delaunay(dim, xyz, cells, f);
  });
  return count;
}

}  // namespace meshswap::quality
