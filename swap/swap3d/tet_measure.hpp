#pragma once
// The quality of one tet under a criterion, as a number where LARGER IS BETTER, and the
// comparison of two configurations by their worst tet.
#include <span>

#include "criteria/criterion.hpp"
#include "swap2d/decide.hpp"
#include "swap3d/face_shape.hpp"

namespace meshswap::swap {

/// max-min-sine: the tet's smallest dihedral sine; min-max-angle: minus its largest
/// dihedral (radians); user: calc_quality, negated when should_minimize(). Delaunay has no
/// tet quality (precondition: not Criterion::delaunay).
double tet_quality(const CriterionChoice& choice, const Point& a, const Point& b, const Point& c, const Point& d);

/// The smallest tet_quality over tets given as 4 points each.
double worst_quality(const CriterionChoice& choice, std::span<const std::array<Point, 4>> tets);

/// What a configuration must be above to beat one whose worst is `now`.
inline double improvement_threshold(double now) { return now + kImprovementMargin; }

/// True when `next` beats `now` by more than kImprovementMargin.
inline bool improves(double now, double next) { return next > improvement_threshold(now); }

}  // namespace meshswap::swap
