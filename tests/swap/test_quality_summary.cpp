#include "quality/summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "quality_meshes.hpp"

namespace meshswap::quality {
namespace {

using test::FlatMesh;

QualitySummary summarize(const FlatMesh& m) { return summarize_quality(m.dim, m.xyz, m.cells); }

std::size_t bin_total(const QualitySummary& s) {
  return std::accumulate(s.angle_bins.begin(), s.angle_bins.end(), std::size_t{0});
}

TEST(QualitySummary, EquilateralPairBinsAllSixAnglesAt60) {
  const double h = std::sqrt(3.0) / 2;
  const FlatMesh m{2, {0, 0, 0, 1, 0, 0, 0.5, h, 0, 1.5, h, 0}, {0, 1, 2, 1, 3, 2}};
  const QualitySummary s = summarize(m);
  EXPECT_EQ(s.dim, 2);
  EXPECT_EQ(s.cells, 2u);
  EXPECT_EQ(s.angle_bins[5] + s.angle_bins[6], 6u);  // 60, on a bin edge
  EXPECT_EQ(bin_total(s), 6u);
  EXPECT_NEAR(s.min_angle_deg, 60.0, 1e-12);
  EXPECT_NEAR(s.max_angle_deg, 60.0, 1e-12);
  EXPECT_NEAR(s.mean_min_sine, h, 1e-15);
  EXPECT_EQ(s.cells_min_below_10(), 0u);
  EXPECT_EQ(s.non_delaunay_facets, 0u);
}

TEST(QualitySummary, ThinRhombusCountsItsBadAngles) {
  // Long diagonal: angles 11.3, 11.3, 157.4 (x2). Short one: 22.6, 78.7, 78.7 (x2).
  const QualitySummary bad = summarize(test::rhombus(true));
  EXPECT_EQ(bin_total(bad), 6u);
  EXPECT_EQ(bad.angle_bins[1], 4u);
  EXPECT_EQ(bad.angle_bins[15], 2u);
  EXPECT_NEAR(bad.max_angle_deg, 180 - 2 * std::atan(0.2) * 180 / std::numbers::pi, 1e-10);
  EXPECT_EQ(bad.non_delaunay_facets, 1u);
  const QualitySummary good = summarize(test::rhombus(false));
  EXPECT_NEAR(good.min_angle_deg, 2 * std::atan(0.2) * 180 / std::numbers::pi, 1e-10);
  EXPECT_EQ(good.non_delaunay_facets, 0u);
  EXPECT_GT(good.mean_min_sine, bad.mean_min_sine);
}

TEST(QualitySummary, CubeIn6Tets) {
  const QualitySummary s = summarize(test::cube_in_6_tets());
  EXPECT_EQ(s.cells, 6u);
  EXPECT_EQ(bin_total(s), 36u);
  EXPECT_EQ(s.angle_bins[4], 12u);  // 45
  EXPECT_EQ(s.angle_bins[5] + s.angle_bins[6], 6u);  // 60, on a bin edge
  EXPECT_EQ(s.angle_bins[8] + s.angle_bins[9], 18u);  // 90, on a bin edge
  EXPECT_NEAR(s.min_angle_deg, 45.0, 1e-12);
  EXPECT_NEAR(s.max_angle_deg, 90.0, 1e-12);
  EXPECT_NEAR(s.mean_min_sine, std::sqrt(0.5), 1e-15);
  EXPECT_EQ(s.non_delaunay_facets, 0u);
}

TEST(QualitySummary, CubeIn5Tets) {
  const double regular = std::acos(1.0 / 3.0), corner = std::acos(1.0 / std::sqrt(3.0));
  const QualitySummary s = summarize(test::cube_in_5_tets());
  EXPECT_EQ(s.cells, 5u);
  EXPECT_EQ(bin_total(s), 30u);
  EXPECT_EQ(s.angle_bins[5], 12u);  // 54.7 at the corner tets' far edges
  EXPECT_EQ(s.angle_bins[7], 6u);   // 70.5 in the regular tet
  EXPECT_NEAR(s.min_angle_deg, corner * 180 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(s.max_angle_deg, 90.0, 1e-12);
  EXPECT_NEAR(s.mean_min_sine, (std::sin(regular) + 4 * std::sin(corner)) / 5, 1e-15);
}

TEST(QualitySummary, NearlyFlatTetIsCountedAsBadBothWays) {
  FlatMesh m{3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 1e-9}, {0, 1, 2, 3}};
  const QualitySummary s = summarize(m);
  EXPECT_EQ(s.cells_min_below_10(), 1u);
  EXPECT_EQ(s.cells_max_above_160(), 1u);
  EXPECT_EQ(s.angle_bins[0], 3u);
  EXPECT_EQ(s.angle_bins[17], 3u);
  EXPECT_LT(s.mean_min_sine, 1e-8);
}

TEST(QualitySummary, EmptyMeshIsAllZeros) {
  const QualitySummary s = summarize_quality(3, {}, {});
  EXPECT_EQ(s.cells, 0u);
  EXPECT_EQ(s.min_angle_deg, 0.0);
  EXPECT_EQ(s.max_angle_deg, 0.0);
  EXPECT_EQ(s.mean_min_sine, 0.0);
  EXPECT_EQ(bin_total(s), 0u);
}

TEST(QualitySummary, CallersMistakesAreRejected) {
  EXPECT_THROW(summarize_quality(3, std::vector<double>{0, 0}, {}), std::invalid_argument);
  EXPECT_THROW(summarize_quality(2, std::vector<double>{0, 0, 0}, {0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(summarize_quality(1, {}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace meshswap::quality
