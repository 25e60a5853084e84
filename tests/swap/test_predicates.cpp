#include "geometry/predicates.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

namespace meshswap::geom {
namespace {

TEST(Predicates, Orient2dSignFollowsTurnDirection) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {2, 0, 0};
  EXPECT_EQ(orient2d(a, b, c), 1);
  EXPECT_EQ(orient2d(a, c, b), -1);
  EXPECT_EQ(orient2d(a, b, d), 0);
}

TEST(Predicates, Orient3dPositiveForRightHandedTet) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {0, 0, 1};
  EXPECT_EQ(orient3d(a, b, c, d), 1);  // det[b-a, c-a, d-a] = det(I) = 1
  EXPECT_EQ(orient3d(b, a, c, d), -1);
  const double e[3] = {1, 1, 0};
  EXPECT_EQ(orient3d(a, b, c, e), 0);
}

TEST(Predicates, IncircleDetectsInsideOutsideAndCocircular) {
  const double a[3] = {1, 0, 0}, b[3] = {0, 1, 0}, c[3] = {-1, 0, 0};
  const double inside[3] = {0, 0.5, 0}, outside[3] = {0, -2, 0}, on[3] = {0, -1, 0};
  EXPECT_EQ(incircle(a, b, c, inside), 1);
  EXPECT_EQ(incircle(a, b, c, outside), -1);
  EXPECT_EQ(incircle(a, b, c, on), 0);
}

TEST(Predicates, InsphereDetectsInsideOutsideAndCospherical) {
  const double a[3] = {1, 0, 0}, b[3] = {0, 1, 0}, c[3] = {-1, 0, 0}, d[3] = {0, 0, 1};
  ASSERT_EQ(orient3d(a, b, c, d), 1);
  const double inside[3] = {0, 0, 0}, outside[3] = {0, 0, -3}, on[3] = {0, 0, -1};
  EXPECT_EQ(insphere(a, b, c, d, inside), 1);
  EXPECT_EQ(insphere(a, b, c, d, outside), -1);
  EXPECT_EQ(insphere(a, b, c, d, on), 0);
}

TEST(Predicates, Orient2dIsExactNearDegeneracy) {
  // b is the double next to the midpoint of a-c: naive floating point may say 0 or flip signs.
  const double a[3] = {0.5, 0.5, 0}, c[3] = {24.0, 24.0, 0};
  const double b[3] = {12.0, 12.0 + 1e-15 * 12.0, 0};
  EXPECT_EQ(orient2d(a, c, b), 1);
}

// ---- the doubles' filter in front of CGAL's gives CGAL's answer -----------------------------
// Against CGAL's exact-constructions kernel (exact arithmetic throughout, no filter of ours):
// random points, points that are coplanar or cospherical exactly (small integers), the same
// moved by one ulp, and all of it scaled far down and far up (x and y by one factor, z by
// another), where products underflow or overflow and the doubles' filter must step aside.

using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = std::array<double, 3>;

Exact::Point_3 exact(const Point& p) { return {p[0], p[1], p[2]}; }

int exact_orient3d(const Point& a, const Point& b, const Point& c, const Point& d) {
  return static_cast<int>(CGAL::orientation(exact(a), exact(b), exact(c), exact(d)));
}

int exact_insphere(const Point& a, const Point& b, const Point& c, const Point& d, const Point& e) {
  return static_cast<int>(CGAL::side_of_oriented_sphere(exact(a), exact(b), exact(c), exact(d), exact(e)));
}

/// Random points of one of the kinds above, at a random scale.
class PointSource {
 public:
  explicit PointSource(unsigned seed) : random_(seed) {}

  Point random_point() { return {unit_(random_), unit_(random_), unit_(random_)}; }
  /// On the unit sphere's lattice points or the plane z = 0, on small integers: exact.
  Point lattice_point(bool on_sphere) {
    static constexpr std::array<Point, 6> kSphere = {{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
    if (on_sphere) return kSphere[random_() % kSphere.size()];
    return {static_cast<double>(random_() % 7) - 3, static_cast<double>(random_() % 7) - 3, 0};
  }
  /// p, maybe moved by an ulp in one coordinate.
  Point nudged(Point p) {
    if (random_() % 2) {
      double& x = p[random_() % 3];
      x = std::nextafter(x, random_() % 2 ? 2.0 : -2.0);
    }
    return p;
  }
  double scale() {
    static constexpr std::array<double, 8> kScales = {1.0, 1e-5, 1e5, 0x1p-520, 0x1p-1000, 0x1p400, 0x1p500, 0x1p900};
    return kScales[random_() % kScales.size()];
  }
  std::mt19937_64& random() { return random_; }

 private:
  std::mt19937_64 random_;
  std::uniform_real_distribution<double> unit_{-1.0, 1.0};
};

Point scaled(Point p, double xy, double z) { return {p[0] * xy, p[1] * xy, p[2] * z}; }

template <std::size_t N>
std::array<Point, N> some_points(PointSource& source) {
  // random; coplanar or cospherical on the lattice; the last point on the first three's
  // plane, rounded
  const int kind = static_cast<int>(source.random()() % 4);
  const double xy = source.scale(), z = source.random()() % 2 ? xy : source.scale();
  std::array<Point, N> out;
  for (Point& p : out) p = kind == 0 || kind == 3 ? source.random_point() : source.nudged(source.lattice_point(kind == 2));
  if (kind == 3) {
    const double s = source.random_point()[0], t = source.random_point()[1];
    for (int k = 0; k < 3; ++k) out[N - 1][k] = out[0][k] + s * (out[1][k] - out[0][k]) + t * (out[2][k] - out[0][k]);
  }
  for (Point& p : out) p = scaled(p, xy, z);
  return out;
}

TEST(Predicates, Orient3dIsCgalsExactAnswerNearAndFarFromDegeneracyAtEveryScale) {
  PointSource source(11);
  int zeros = 0;
  for (int round = 0; round < 200'000; ++round) {
    const auto [a, b, c, d] = some_points<4>(source);
    const int expected = exact_orient3d(a, b, c, d);
    ASSERT_EQ(orient3d(a.data(), b.data(), c.data(), d.data()), expected) << "round " << round;
    zeros += expected == 0;
  }
  EXPECT_GT(zeros, 1000);  // the degenerate cases were there
}

TEST(Predicates, InsphereIsCgalsExactAnswerNearAndFarFromDegeneracyAtEveryScale) {
  PointSource source(12);
  int zeros = 0;
  for (int round = 0; round < 200'000; ++round) {
    const auto [a, b, c, d, e] = some_points<5>(source);
    const int expected = exact_insphere(a, b, c, d, e);
    ASSERT_EQ(insphere(a.data(), b.data(), c.data(), d.data(), e.data()), expected) << "round " << round;
    zeros += expected == 0;
  }
  EXPECT_GT(zeros, 1000);
}

}  // namespace
}  // namespace meshswap::geom
