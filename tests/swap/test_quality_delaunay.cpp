#include "quality/delaunay.hpp"

#include <gtest/gtest.h>

#include <utility>

#include "quality_meshes.hpp"

namespace meshswap::quality {
namespace {

using test::FlatMesh;

std::size_t count(const FlatMesh& m) { return count_non_delaunay_facets(m.dim, m.xyz, m.cells); }

TEST(QualityDelaunay, CoCircularSquareIsDelaunay) {
  EXPECT_EQ(count(test::square_in_2_triangles()), 0u);
}

TEST(QualityDelaunay, ThinRhombusCutAlongItsLongDiagonalIsNot) {
  EXPECT_EQ(count(test::rhombus(true)), 1u);
  EXPECT_EQ(count(test::rhombus(false)), 0u);
}

TEST(QualityDelaunay, CountDoesNotDependOnCellOrientation) {
  FlatMesh m = test::rhombus(true);
  std::swap(m.cells[0], m.cells[1]);  // cell 0 now clockwise
  EXPECT_EQ(count(m), 1u);
}

TEST(QualityDelaunay, CoSphericalPairOfTetsIsDelaunay) {
  const double origin[3] = {0, 0, 0}, far_corner[3] = {1, 1, 1};
  EXPECT_EQ(count(test::two_tets(origin, far_corner)), 0u);
  EXPECT_EQ(count(test::three_tets(origin, far_corner)), 0u);
}

TEST(QualityDelaunay, FlatPairOfTetsIsNotButItsThreeTetSwapIs) {
  // Both apexes close to the face x+y+z=1 on the line through its centroid: the sphere
  // through the face and one apex swallows the other.
  const double below[3] = {0.3, 0.3, 0.3}, above[3] = {0.4, 0.4, 0.4};
  EXPECT_EQ(count(test::two_tets(below, above)), 1u);
  EXPECT_EQ(count(test::three_tets(below, above)), 0u);
}

TEST(QualityDelaunay, TallPairOfTetsIsButItsThreeTetSwapFailsOnAllThreeFaces) {
  // The apex below moved off the cube's circumsphere, outward. By symmetry the three faces
  // around edge 3-4 agree, and one must fail since the two-tet mesh is the Delaunay one.
  const double below[3] = {-0.1, -0.1, -0.1}, above[3] = {1, 1, 1};
  EXPECT_EQ(count(test::two_tets(below, above)), 0u);
  EXPECT_EQ(count(test::three_tets(below, above)), 3u);
}

TEST(QualityDelaunay, CubeSplitsAreDelaunayAllCornersCoSpherical) {
  EXPECT_EQ(count(test::cube_in_6_tets()), 0u);
  EXPECT_EQ(count(test::cube_in_5_tets()), 0u);
}

}  // namespace
}  // namespace meshswap::quality
