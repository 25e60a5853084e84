// The paper's Rand1 and Rand2 meshes against figures not computed by this code: for Rand1 the
// project lead's (meshio + numpy), for Rand2 the "before swapping" line of
// ../shared/data/README.md.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <optional>
#include <string>
#include <utility>

#include "quality/facets.hpp"
#include "quality/summary.hpp"
#include "quality/table.hpp"
#include "quality_meshes.hpp"

namespace meshswap::quality {
namespace {

using test::FlatMesh;

// Just enough of legacy VTK ASCII: POINTS n <type>, then CELLS m size with "4 a b c d" rows.
std::optional<FlatMesh> read_vtk_tets(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  FlatMesh m{3, {}, {}};
  std::string word;
  while (in >> word) {
    if (word == "POINTS") {
      std::size_t n = 0;
      in >> n >> word;
      m.xyz.resize(3 * n);
      for (double& x : m.xyz) in >> x;
    } else if (word == "CELLS") {
      std::size_t n = 0, size = 0;
      in >> n >> size;
      for (std::size_t c = 0; c < n; ++c) {
        std::uint32_t k = 0, v = 0;
        in >> k;
        EXPECT_EQ(k, 4u) << "cell " << c << " is not a tet";
        for (std::uint32_t i = 0; i < k; ++i) in >> v, m.cells.push_back(v);
      }
    }
  }
  return m;
}

std::optional<FlatMesh> shared_mesh(const char* name) {
  const char* dir = std::getenv("MESHSWAP_SHARED_DATA");
  if (!dir) return std::nullopt;
  return read_vtk_tets(std::filesystem::path(dir) / name);
}

std::optional<FlatMesh> rand1() { return shared_mesh("rand1.vtk"); }

TEST(QualityRand1, MatchesIndependentFigures) {
  std::optional<FlatMesh> m = rand1();
  if (!m) GTEST_SKIP() << "MESHSWAP_SHARED_DATA/rand1.vtk not found (../shared/data absent)";
  ASSERT_EQ(m->xyz.size(), 3u * 1086);
  ASSERT_EQ(m->cells.size(), 4u * 5104);
  test::orient_positively(*m);

  const QualitySummary s = summarize_quality(3, m->xyz, m->cells);
  std::cout << format_quality_table(s, nullptr);
  EXPECT_EQ(s.cells, 5104u);
  EXPECT_NEAR(s.min_angle_deg, 0.3224, 1e-3);
  EXPECT_NEAR(s.max_angle_deg, 178.9667, 1e-3);
  EXPECT_EQ(s.cells_min_below_10(), 724u);
  EXPECT_EQ(s.cells_max_above_160(), 654u);
  EXPECT_NEAR(s.mean_min_sine, 0.391, 1e-3);
  EXPECT_EQ(std::accumulate(s.angle_bins.begin(), s.angle_bins.end(), std::size_t{0}), 6u * 5104);
}

// Counted apart from this code, in exact rational arithmetic over the same doubles (a Python
// script: a dict of sorted faces and 5x5 lifted determinants): 10060 interior faces, 296 on
// the boundary, 2577 with the opposite vertex strictly inside, 52 exactly co-spherical.
TEST(QualityRand1, InteriorFacesAndDelaunayCountMatchAnExactRecount) {
  std::optional<FlatMesh> m = rand1();
  if (!m) GTEST_SKIP() << "MESHSWAP_SHARED_DATA/rand1.vtk not found (../shared/data absent)";
  test::orient_positively(*m);
  EXPECT_EQ(interior_facets(3, 1086, m->cells).size(), 10060u);
  EXPECT_EQ(summarize_quality(3, m->xyz, m->cells).non_delaunay_facets, 2577u);
}

TEST(QualityRand1, DelaunayCountDoesNotDependOnCellOrientation) {
  std::optional<FlatMesh> m = rand1();
  if (!m) GTEST_SKIP() << "MESHSWAP_SHARED_DATA/rand1.vtk not found (../shared/data absent)";
  test::orient_positively(*m);
  const QualitySummary positive = summarize_quality(3, m->xyz, m->cells);
  for (std::size_t c = 0; c < m->cells.size(); c += 8) std::swap(m->cells[c], m->cells[c + 1]);
  const QualitySummary mixed = summarize_quality(3, m->xyz, m->cells);
  EXPECT_EQ(mixed.non_delaunay_facets, positive.non_delaunay_facets);
  EXPECT_NEAR(mixed.mean_min_sine, positive.mean_min_sine, 1e-12);
}

TEST(QualityRand2, MatchesIndependentFigures) {
  std::optional<FlatMesh> m = shared_mesh("rand2.vtk");
  if (!m) GTEST_SKIP() << "MESHSWAP_SHARED_DATA/rand2.vtk not found (../shared/data absent)";
  ASSERT_EQ(m->cells.size(), 4u * 25704);
  test::orient_positively(*m);
  const QualitySummary s = summarize_quality(3, m->xyz, m->cells);
  EXPECT_NEAR(s.min_angle_deg, 0.1019, 1e-3);
  EXPECT_NEAR(s.max_angle_deg, 179.8353, 1e-3);
  EXPECT_EQ(s.cells_min_below_10(), 6124u);
  EXPECT_EQ(s.cells_max_above_160(), 5674u);
  EXPECT_NEAR(s.mean_min_sine, 0.328, 1e-3);
}

}  // namespace
}  // namespace meshswap::quality
