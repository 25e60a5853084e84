#include "swap2d/decide.hpp"

#include <algorithm>

#include "geometry/predicates.hpp"
#include "quality/angles.hpp"

namespace meshswap::swap {
namespace {

using Triangle = std::array<const EdgeQuad::Point*, 3>;

// The two triangles before and after the swap (see edge_quad.hpp).
std::array<Triangle, 2> before(const EdgeQuad& q) { return {{{&q.a, &q.b, &q.c}, {&q.b, &q.a, &q.d}}}; }
std::array<Triangle, 2> after(const EdgeQuad& q) { return {{{&q.a, &q.d, &q.c}, {&q.d, &q.b, &q.c}}}; }

double min_sine(const Triangle& t) { return quality::triangle_min_sine(t[0]->data(), t[1]->data(), t[2]->data()); }
double max_angle(const Triangle& t) { return quality::triangle_max_angle(t[0]->data(), t[1]->data(), t[2]->data()); }
double user_quality(const QualMeasure& m, const Triangle& t) {
  const std::array<std::array<double, 3>, 3> cell{*t[0], *t[1], *t[2]};
  return m.calc_quality(cell);
}

/// Whether the worst value over the triangles of `next` beats that of `now` by the margin;
/// `minimize` says which way is better.
template <typename Value>
bool worst_improves(const std::array<Triangle, 2>& now, const std::array<Triangle, 2>& next, bool minimize,
                    Value value) {
  auto worst = [&](const std::array<Triangle, 2>& ts) {
    const double v0 = value(ts[0]), v1 = value(ts[1]);
    return minimize ? std::max(v0, v1) : std::min(v0, v1);
  };
  const double w_now = worst(now), w_next = worst(next);
  return minimize ? w_next < w_now - kImprovementMargin : w_next > w_now + kImprovementMargin;
}

}  // namespace

bool is_strictly_convex(const EdgeQuad& q) {
  return geom::orient2d(q.a.data(), q.d.data(), q.c.data()) > 0 && geom::orient2d(q.d.data(), q.b.data(), q.c.data()) > 0;
}

bool swap_improves(const CriterionChoice& choice, const EdgeQuad& q) {
  switch (choice.criterion) {
    case Criterion::delaunay:
      return geom::incircle(q.a.data(), q.b.data(), q.c.data(), q.d.data()) > 0;
    case Criterion::max_min_sine:
      return worst_improves(before(q), after(q), false, min_sine);
    case Criterion::min_max_angle:
      return worst_improves(before(q), after(q), true, max_angle);
    case Criterion::user:
      return worst_improves(before(q), after(q), choice.user->should_minimize(),
                            [&](const Triangle& t) { return user_quality(*choice.user, t); });
  }
  return false;
}

}  // namespace meshswap::swap
