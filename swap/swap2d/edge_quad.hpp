#pragma once
// The local configuration of a 2D edge swap.
//
//            c
//           / \          The edge (a, b) has T0 = (a, b, c) on its left and
//          / T0\         T1 = (b, a, d) on its right, both counter-clockwise.
//         a-----b        The swap replaces it by the edge (c, d), with
//          \ T1/         T0' = (a, d, c) and T1' = (d, b, c), also counter-clockwise
//           \ /          exactly when the quadrilateral a d b c is strictly convex.
//            d
#include <array>

namespace meshswap::swap {

struct EdgeQuad {
  using Point = std::array<double, 3>;
  Point a, b, c, d;
};

/// Exact: both triangles after the swap are strictly counter-clockwise.
bool is_strictly_convex(const EdgeQuad& q);

}  // namespace meshswap::swap
