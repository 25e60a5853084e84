#include "gen/cube_model.hpp"

#include <gtest/gtest.h>

#include <set>

#include "geometry/predicates.hpp"

namespace meshswap::gen {
namespace {

TEST(CubeModel, KuhnTetsArePositiveShareTheDiagonalAndFillTheCube) {
  const std::vector<double> xyz = cube::corner_xyz();
  const std::vector<std::uint32_t> tets = cube::kuhn_tets();
  ASSERT_EQ(tets.size(), 24u);
  std::set<std::set<std::uint32_t>> distinct;
  for (std::size_t t = 0; t < 6; ++t) {
    const std::uint32_t* v = &tets[4 * t];
    EXPECT_EQ(geom::orient3d(&xyz[3 * v[0]], &xyz[3 * v[1]], &xyz[3 * v[2]], &xyz[3 * v[3]]), 1);
    const std::set<std::uint32_t> s(v, v + 4);
    EXPECT_TRUE(s.count(0) && s.count(7));
    distinct.insert(s);
  }
  EXPECT_EQ(distinct.size(), 6u);
}

TEST(CubeModel, EdgeCornersDifferInOneCoordinate) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (int e = 0; e < cube::kEdges; ++e) {
    const auto [a, b] = cube::edge_corners(e);
    EXPECT_LT(a, b);
    EXPECT_EQ(__builtin_popcount(a ^ b), 1);
    edges.insert({a, b});
  }
  EXPECT_EQ(edges.size(), 12u);
}

TEST(CubeModel, FaceOfTriangleByCommonCoordinate) {
  EXPECT_EQ(cube::face_of({0, 2, 6}), (io::ModelRef{2, 1}));  // x = -1
  EXPECT_EQ(cube::face_of({1, 3, 7}), (io::ModelRef{2, 2}));  // x = +1
  EXPECT_EQ(cube::face_of({4, 5, 7}), (io::ModelRef{2, 6}));  // z = +1
}

}  // namespace
}  // namespace meshswap::gen
