#include "geometry/predicates.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace meshswap::geom
