#pragma once
// Where the segment between the apexes of two tets passes their shared face (Joe's taxonomy,
// the paper's Figure 1, geometric part). Exact.
//
//              d               The face (a, b, c) is shared by the tets (a, b, c, d), positive,
//            / | \             and (a, c, b, e). sigma_ab = orient3d(a, b, e, d) is the sign of
//           a--+--c            the new tet (a, b, e, d) a 2-3 swap would make; likewise
//            \ | /             sigma_bc and sigma_ca.
//              e
//   all three > 0               the segment de crosses the face inside: a 2-3 swap is possible
//   one < 0, two > 0            de passes beyond that edge: 3-2 (edge of 3 tets) or edge swap
//   one = 0, two > 0            d, e and that edge are coplanar: 2-2, 4-4 or edge swap
//   otherwise                   no face swap (beyond two edges, or through a vertex)
#include <array>

namespace meshswap::swap {

using Point = std::array<double, 3>;

enum class FaceShape { crosses_inside, beyond_edge, coplanar_with_edge, unswappable };

struct FaceGeometry {
  FaceShape shape;
  int edge;  ///< for beyond_edge and coplanar_with_edge: 0 (a b), 1 (b c), 2 (c a)
};

/// Precondition: orient3d(a, b, c, d) > 0 > orient3d(a, b, c, e).
FaceGeometry classify_face(const Point& a, const Point& b, const Point& c, const Point& d, const Point& e);

}  // namespace meshswap::swap
