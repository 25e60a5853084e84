#include "quality/angles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace meshswap::quality {
namespace {

constexpr double kPi = std::numbers::pi;
double deg(double rad) { return rad * 180.0 / kPi; }

std::vector<double> sorted_degrees(const auto& radians) {
  std::vector<double> d;
  for (double r : radians) d.push_back(deg(r));
  std::sort(d.begin(), d.end());
  return d;
}

void expect_degrees(const auto& radians, std::vector<double> want) {
  const std::vector<double> got = sorted_degrees(radians);
  std::sort(want.begin(), want.end());
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-9) << i;
}

TEST(QualityAngles, RightIsoscelesTriangleIs90_45_45) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
  const auto angles = triangle_angles(a, b, c);
  EXPECT_NEAR(deg(angles[0]), 90.0, 1e-12);
  EXPECT_NEAR(deg(angles[1]), 45.0, 1e-12);
  EXPECT_NEAR(deg(angles[2]), 45.0, 1e-12);
  EXPECT_NEAR(triangle_min_sine(a, b, c), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(triangle_max_angle(a, b, c), kPi / 2, 1e-15);
}

TEST(QualityAngles, TriangleAnglesIgnoreOrientation) {
  const double a[3] = {0.2, 0.1, 0}, b[3] = {3, 0.5, 0}, c[3] = {1, 2, 0};
  const auto ccw = triangle_angles(a, b, c), cw = triangle_angles(a, c, b);
  EXPECT_DOUBLE_EQ(ccw[0], cw[0]);
  EXPECT_DOUBLE_EQ(ccw[1], cw[2]);
  EXPECT_NEAR(ccw[0] + ccw[1] + ccw[2], kPi, 1e-14);
}

TEST(QualityAngles, NearlyFlatTriangleHasNoNaN) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0.5, 1e-15, 0};
  const auto angles = triangle_angles(a, b, c);
  for (double x : angles) EXPECT_FALSE(std::isnan(x));
  EXPECT_NEAR(angles[2], kPi, 1e-12);
  EXPECT_NEAR(angles[0], 2e-15, 1e-27);  // tiny but not lost: no acos
  EXPECT_LT(triangle_min_sine(a, b, c), 1e-14);
}

TEST(QualityAngles, RegularTetDihedralsAreAcosOneThird) {
  const double a[3] = {1, 1, 1}, b[3] = {1, -1, -1}, c[3] = {-1, 1, -1}, d[3] = {-1, -1, 1};
  const double want = deg(std::acos(1.0 / 3.0));
  EXPECT_NEAR(want, 70.528779, 1e-6);
  for (double x : tet_dihedral_angles(a, b, c, d)) EXPECT_NEAR(deg(x), want, 1e-12);
  EXPECT_NEAR(tet_min_sine(a, b, c, d), std::sqrt(8.0) / 3.0, 1e-15);
}

TEST(QualityAngles, CubeCornerTetIsThreeRightAnglesAndThreeOf54_7) {
  const double o[3] = {0, 0, 0}, x[3] = {1, 0, 0}, y[3] = {0, 1, 0}, z[3] = {0, 0, 1};
  const double far = deg(std::acos(1.0 / std::sqrt(3.0)));  // face x+y+z=1 against x=0
  // Edges o-x, o-y, o-z carry the right angles.
  const auto angles = tet_dihedral_angles(o, x, y, z);
  EXPECT_NEAR(deg(angles[0]), 90.0, 1e-12);
  EXPECT_NEAR(deg(angles[1]), 90.0, 1e-12);
  EXPECT_NEAR(deg(angles[2]), 90.0, 1e-12);
  expect_degrees(angles, {90, 90, 90, far, far, far});
}

TEST(QualityAngles, KuhnTetOfTheCubeIs45_45_60_90_90_90) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {1, 1, 0}, d[3] = {1, 1, 1};
  expect_degrees(tet_dihedral_angles(a, b, c, d), {45, 45, 60, 90, 90, 90});
  const auto x = tet_extremes(a, b, c, d);
  EXPECT_NEAR(deg(x.min_angle), 45.0, 1e-12);
  EXPECT_NEAR(deg(x.max_angle), 90.0, 1e-12);
  EXPECT_NEAR(x.min_sine, std::sqrt(0.5), 1e-15);
}

TEST(QualityAngles, NearlyFlatTetHasDihedralsNear0AndNear180) {
  // The apex hovers over the inside of the base: base edges ~0, side edges ~180 degrees.
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {0.3, 0.3, 1e-13};
  const auto angles = tet_dihedral_angles(a, b, c, d);
  for (double x : angles) EXPECT_FALSE(std::isnan(x));
  // kTetEdges: a-b, a-c, b-c are base edges; a-d, b-d, c-d are side edges.
  for (int e : {0, 1, 3}) EXPECT_LT(deg(angles[e]), 1e-9) << e;
  for (int e : {2, 4, 5}) EXPECT_GT(deg(angles[e]), 180 - 1e-9) << e;
  EXPECT_LT(tet_min_sine(a, b, c, d), 1e-11);
  EXPECT_GT(tet_max_dihedral(a, b, c, d), kPi - 1e-11);
}

TEST(QualityAngles, ExactlyFlatAndCollapsedTetsStayInRange) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {0.3, 0.3, 0};
  for (double x : tet_dihedral_angles(a, b, c, d)) {
    EXPECT_TRUE(x == 0.0 || x == kPi) << x;
  }
  for (double x : tet_dihedral_angles(a, a, c, d)) EXPECT_EQ(x, 0.0);
  EXPECT_EQ(tet_min_sine(a, a, c, d), 0.0);
}

// An independent formula: pi minus the angle between outward face normals, by acos.
double dihedral_by_normals(const double* p[4], int i, int j) {
  int k = -1, l = -1;
  for (int m = 0; m < 4; ++m) {
    if (m != i && m != j) (k < 0 ? k : l) = m;
  }
  auto outward_normal = [&](int opposite) {
    int f[3], n = 0;
    for (int m = 0; m < 4; ++m) {
      if (m != opposite) f[n++] = m;
    }
    double u[3], v[3], w[3], out[3];
    for (int t = 0; t < 3; ++t) {
      u[t] = p[f[1]][t] - p[f[0]][t];
      v[t] = p[f[2]][t] - p[f[0]][t];
      w[t] = p[opposite][t] - p[f[0]][t];
    }
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
    const double side = out[0] * w[0] + out[1] * w[1] + out[2] * w[2];
    const double len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
    for (double& x : out) x *= (side > 0 ? -1.0 : 1.0) / len;
    return std::vector<double>(out, out + 3);
  };
  const auto nk = outward_normal(k), nl = outward_normal(l);
  return kPi - std::acos(nk[0] * nl[0] + nk[1] * nl[1] + nk[2] * nl[2]);
}

// Four corners, each coordinate uniform in [-1, 1).
void random_corners(std::mt19937& rng, double (&xyz)[4][3]) {
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  for (auto& v : xyz) {
    for (double& x : v) x = coord(rng);
  }
}

TEST(QualityAngles, DihedralsAgreeWithFaceNormalFormulaOnRandomTets) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 1000; ++trial) {
    double xyz[4][3];
    random_corners(rng, xyz);
    const double* p[4] = {xyz[0], xyz[1], xyz[2], xyz[3]};
    const auto angles = tet_dihedral_angles(p[0], p[1], p[2], p[3]);
    const auto sines = tet_dihedral_sincos(p[0], p[1], p[2], p[3]);
    for (int e = 0; e < 6; ++e) {
      const double want = dihedral_by_normals(p, kTetEdges[e][0], kTetEdges[e][1]);
      if (std::abs(std::cos(want)) > 0.999) continue;  // acos is the inaccurate one there
      EXPECT_NEAR(angles[e], want, 1e-9) << "trial " << trial << " edge " << e;
      EXPECT_NEAR(sines[e].sine(), std::sin(want), 1e-9);
    }
  }
}

// tet_min_sine (areas and edge lengths) against the angle formula's sines, on random tets
// and on slivers (a fourth vertex ever closer to the plane of the other three), both
// orientations: equal up to rounding. (The volume of a flat tet loses digits to
// cancellation in either formula, by an amount that depends on the vertex order: hence the
// absolute part of the tolerance.)
TEST(QualityAngles, MinSineFromAreasAgreesWithTheDihedralSines) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3000; ++trial) {
    double xyz[4][3];
    random_corners(rng, xyz);
    if (trial >= 1000) {  // a sliver: the base on z = 0, the apex down to 1e-12 above it
      xyz[3][2] = std::ldexp(xyz[3][2], -(trial % 40));
      xyz[0][2] = xyz[1][2] = xyz[2][2] = 0;
    }
    const double* p[4] = {xyz[0], xyz[1], xyz[2], xyz[3]};
    double want = 1;
    for (const ScaledSinCos& x : tet_dihedral_sincos(p[0], p[1], p[2], p[3])) want = std::min(want, x.sine());
    EXPECT_NEAR(tet_min_sine(p[0], p[1], p[2], p[3]), want, 1e-13 * want + 1e-15) << "trial " << trial;
    EXPECT_NEAR(tet_min_sine(p[1], p[0], p[2], p[3]), want, 1e-13 * want + 1e-15) << "trial " << trial << ", inverted";
  }
}

}  // namespace
}  // namespace meshswap::quality
