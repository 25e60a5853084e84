#include "quality/facets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "quality_meshes.hpp"

namespace meshswap::quality {
namespace {

using test::FlatMesh;

std::vector<std::uint32_t> facet_vertices(const FlatMesh& m, FacetId id) {
  const FacetId per = static_cast<FacetId>(m.dim + 1), base = id / per * per;
  std::vector<std::uint32_t> v;
  for (FacetId i = base; i < base + per; ++i) {
    if (i != id) v.push_back(m.cells[i]);
  }
  std::sort(v.begin(), v.end());
  return v;
}

// Both sides name the same vertices, from two different cells.
void expect_consistent(const FlatMesh& m, const std::vector<InteriorFacet>& facets) {
  const FacetId per = static_cast<FacetId>(m.dim + 1);
  for (const InteriorFacet& f : facets) {
    EXPECT_LT(f.side[0], f.side[1]);
    EXPECT_NE(f.side[0] / per, f.side[1] / per);
    EXPECT_EQ(facet_vertices(m, f.side[0]), facet_vertices(m, f.side[1]));
  }
}

TEST(QualityFacets, SquareHasItsDiagonalInside) {
  const FlatMesh m = test::square_in_2_triangles();
  const auto facets = interior_facets(2, 4, m.cells);
  ASSERT_EQ(facets.size(), 1u);
  EXPECT_EQ(facet_vertices(m, facets[0].side[0]), (std::vector<std::uint32_t>{0, 2}));
  expect_consistent(m, facets);
}

TEST(QualityFacets, CubeIn6TetsHas6InteriorFaces) {
  // 24 faces: 12 on the cube's boundary (2 per side), the other 12 paired.
  const FlatMesh m = test::cube_in_6_tets();
  const auto facets = interior_facets(3, 8, m.cells);
  EXPECT_EQ(facets.size(), 6u);
  expect_consistent(m, facets);
}

TEST(QualityFacets, CubeIn5TetsHasTheCentralTetsFacesInside) {
  const FlatMesh m = test::cube_in_5_tets();
  const auto facets = interior_facets(3, 8, m.cells);
  ASSERT_EQ(facets.size(), 4u);
  for (const InteriorFacet& f : facets) EXPECT_EQ(f.side[0] / 4, 0u);  // cell 0 is central
  expect_consistent(m, facets);
}

TEST(QualityFacets, VisitorSeesTheSameFacetsInTheSameOrder) {
  const FlatMesh m = test::cube_in_6_tets();
  const auto stored = interior_facets(3, 8, m.cells);
  std::vector<InteriorFacet> visited;
  for_each_interior_facet(3, 8, m.cells, [&](const InteriorFacet& f) { visited.push_back(f); });
  ASSERT_EQ(visited.size(), stored.size());
  for (std::size_t i = 0; i < stored.size(); ++i) {
    EXPECT_EQ(visited[i].side[0], stored[i].side[0]);
    EXPECT_EQ(visited[i].side[1], stored[i].side[1]);
  }
}

TEST(QualityFacets, IsolatedCellsHaveNone) {
  EXPECT_TRUE(interior_facets(3, 8, {0, 1, 2, 3, 4, 5, 6, 7}).empty());
  EXPECT_TRUE(interior_facets(2, 0, {}).empty());
}

TEST(QualityFacets, FacetInThreeCellsIsRejectedByName) {
  try {
    interior_facets(2, 5, {0, 1, 2, 1, 0, 3, 0, 1, 4});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("facet (0, 1)"), std::string::npos) << e.what();
  }
}

TEST(QualityFacets, BadCellsAreRejected) {
  EXPECT_THROW(interior_facets(3, 4, {0, 1, 2}), std::invalid_argument);       // 3 of 4
  EXPECT_THROW(interior_facets(3, 4, {0, 1, 2, 4}), std::invalid_argument);    // no vertex 4
  EXPECT_THROW(interior_facets(3, 4, {0, 1, 2, 1}), std::invalid_argument);    // 1 twice
  EXPECT_THROW(interior_facets(4, 5, {0, 1, 2, 3, 4}), std::invalid_argument);  // 4D
}

}  // namespace
}  // namespace meshswap::quality
