#pragma once
// Should a 2D edge be swapped? The criterion decides on the quadrilateral alone.
#include "criteria/criterion.hpp"
#include "swap2d/edge_quad.hpp"

namespace meshswap::swap {

/// The criterion and, for Criterion::user, the measure (not owned, must outlive the use).
struct CriterionChoice {
  Criterion criterion = Criterion::delaunay;
  const QualMeasure* user = nullptr;
};

/// True when swapping (a, b) to (c, d) strictly improves the configuration:
///  - delaunay: d is strictly inside the circumcircle of (a, b, c) (exact);
///  - max-min-sine: the smallest of the two triangles' minimum angle sines grows by more
///    than kImprovementMargin (in 2D the same as max-min angle);
///  - min-max-angle: the largest of the two triangles' largest angles shrinks by more
///    than kImprovementMargin (radians);
///  - user: the worse of the two triangles' qualities improves by more than the margin.
/// Precondition: is_strictly_convex(q).
bool swap_improves(const CriterionChoice& choice, const EdgeQuad& q);

}  // namespace meshswap::swap
