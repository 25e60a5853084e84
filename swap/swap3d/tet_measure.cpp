#include "swap3d/tet_measure.hpp"

#include <algorithm>
#include <limits>

#include "quality/angles.hpp"

namespace meshswap::swap {

double tet_quality(const CriterionChoice& choice, const Point& a, const Point& b, const Point& c, const Point& d) {
  switch (choice.criterion) {
    case Criterion::max_min_sine: return quality::tet_min_sine(a.data(), b.data(), c.data(), d.data());
    case Criterion::min_max_angle: return -quality::tet_max_dihedral(a.data(), b.data(), c.data(), d.data());
    case Criterion::user: {
      const std::array<std::array<double, 3>, 4> cell{a, b, c, d};
      const double q = choice.user->calc_quality(cell);
      return choice.user->should_minimize() ? -q : q;
    }
    case Criterion::delaunay: break;
  }
  return 0;
}

double worst_quality(const CriterionChoice& choice, std::span<const std::array<Point, 4>> tets) {
  double worst = std::numeric_limits<double>::infinity();
  for (const auto& t : tets) worst = std::min(worst, tet_quality(choice, t[0], t[1], t[2], t[3]));
  return worst;
}

}  // namespace meshswap::swap
