#include "gen/face_sides.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gen/random_points.hpp"
#include "geometry/predicates.hpp"

namespace meshswap::gen {
namespace {

int reference(const double* const x[4], const double* p, unsigned i) {
  const double* c[4] = {x[0], x[1], x[2], x[3]};
  c[i] = p;
  return geom::orient3d(c[0], c[1], c[2], c[3]);
}

void expect_matches(const double* const x[4], const double* p) {
  const FaceSides sides(x, p);
  for (unsigned i = 0; i < 4; ++i) ASSERT_EQ(sides.of(i), reference(x, p, i)) << "face " << i;
}

TEST(FaceSides, MatchesOrient3dOnRandomPoints) {
  std::vector<double> xyz;
  RandomPoints(9).draw(5 * 2000, xyz);
  for (std::size_t k = 0; k < 2000; ++k) {
    const double* base = &xyz[15 * k];
    const double* const x[4] = {base, base + 3, base + 6, base + 9};
    expect_matches(x, base + 12);
  }
}

// Points on, and one ulp off, the planes of faces: where the filter must give way.
TEST(FaceSides, MatchesOrient3dOnAndNearFacePlanes) {
  const double a[3] = {0.1, 0.2, 0.3}, b[3] = {0.7, -0.1, 0.2}, c[3] = {-0.3, 0.6, 0.1},
               d[3] = {0.2, 0.1, 0.9};
  const double* const x[4] = {a, b, c, d};
  std::mt19937_64 engine(3);
  for (int k = 0; k < 2000; ++k) {
    // p = a + s (b - a) + t (c - a): on the plane of face 3 up to rounding, then nudged.
    const double s = coordinate_from_bits(engine()), t = coordinate_from_bits(engine());
    double p[3];
    for (int i = 0; i < 3; ++i) p[i] = a[i] + s * (b[i] - a[i]) + t * (c[i] - a[i]);
    const int nudge = k % 3 - 1;
    p[2] = nudge == 0 ? p[2] : std::nextafter(p[2], nudge * 2.0);
    expect_matches(x, p);
  }
  const double mid_ab[3] = {0.4, 0.05, 0.25};  // exactly on the edge a b (all exact)
  expect_matches(x, mid_ab);
  expect_matches(x, a);
}

}  // namespace
}  // namespace meshswap::gen
