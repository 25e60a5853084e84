#pragma once
// Local Delaunay test of interior facets, on the exact predicates of geometry/.
//
//          q1          The facet (a, b) between cells c1 = (a, b, q1) and c0 = (b, a, q0)
//         /  \         is locally Delaunay unless q1 lies strictly inside the circumcircle
//        a----b        of c0 (in 3D: circumsphere). For two positively oriented cells on
//         \  /         either side of the facet this is the same as q0 strictly inside that
//          q0          of c1: both are the sign of one lifted determinant. Co-circular and
//                      co-spherical points are Delaunay, so a tie never asks for a swap.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "quality/facets.hpp"

namespace meshswap::quality {

/// Exact. A flat cell has no circumball: its side is then decided from the other cell.
bool is_locally_delaunay(int dim, std::span<const double> xyz,
                         const std::vector<std::uint32_t>& cells, const InteriorFacet& facet);

/// The number of interior facets (each counted once) that are not locally Delaunay.
/// Throws std::invalid_argument as check_flat_mesh and interior_facets do.
std::size_t count_non_delaunay_facets(int dim, std::span<const double> xyz,
                                      const std::vector<std::uint32_t>& cells);

}  // namespace meshswap::quality
