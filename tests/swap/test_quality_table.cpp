#include "quality/table.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace meshswap::quality {
namespace {

QualitySummary sample(std::size_t cells, std::size_t non_delaunay) {
  QualitySummary s{};
  s.dim = 3;
  s.cells = cells;
  s.min_angle_deg = 0.3224;
  s.max_angle_deg = 178.9667;
  s.angle_bins[0] = 1234;
  s.angle_bins[17] = 5;
  s.cells_min_below[1] = 724;
  s.cells_max_above[1] = 654;
  s.mean_min_sine = 0.391;
  s.non_delaunay_facets = non_delaunay;
  return s;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(QualityTable, OneSummaryIsOneColumn) {
  const std::string text = format_quality_table(sample(5104, 77), nullptr);
  const auto rows = lines(text);
  EXPECT_EQ(rows.size(), 12u + 1 + 18);  // 12 figures (7 counts by angle), the histogram's title, 18 bins
  EXPECT_NE(text.find("min dihedral (deg)"), std::string::npos);
  EXPECT_NE(text.find("0.3224"), std::string::npos);
  EXPECT_NE(text.find("178.9667"), std::string::npos);
  EXPECT_NE(text.find("  [170,180]"), std::string::npos);
  EXPECT_EQ(text.find("after"), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
}

TEST(QualityTable, TwoSummariesSitSideBySide) {
  const QualitySummary before = sample(5104, 77), after = sample(5900, 0);
  const std::string text = format_quality_table(before, &after);
  const auto rows = lines(text);
  ASSERT_EQ(rows.size(), 1u + 12 + 1 + 18);
  EXPECT_NE(rows[0].find("before"), std::string::npos);
  EXPECT_NE(rows[0].find("after"), std::string::npos);
  EXPECT_NE(rows[1].find("5104"), std::string::npos);
  EXPECT_NE(rows[1].find("5900"), std::string::npos);
  for (const std::string& row : rows) EXPECT_LE(row.size(), 50u) << row;
}

TEST(QualityTable, TwoDimensionalMeshesSpeakOfAngles) {
  QualitySummary s = sample(10, 0);
  s.dim = 2;
  const std::string text = format_quality_table(s, nullptr);
  EXPECT_NE(text.find("triangles"), std::string::npos);
  EXPECT_NE(text.find("min angle (deg)"), std::string::npos);
}

}  // namespace
}  // namespace meshswap::quality
