#include "gen/random_cube.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <string>

#include "geometry/predicates.hpp"
#include "mesh_checks.hpp"

namespace meshswap::gen {
namespace {

using test::point;

bool is_corner(const double* p) {
  return std::abs(p[0]) == 1 && std::abs(p[1]) == 1 && std::abs(p[2]) == 1;
}

bool strictly_inside_cube(const double* p) {
  return std::abs(p[0]) < 1 && std::abs(p[1]) < 1 && std::abs(p[2]) < 1;
}

class RandomCube : public testing::Test {
 protected:
  static void SetUpTestSuite() { mesh_ = new io::MeshData(random_cube(kPoints, 42)); }
  static void TearDownTestSuite() { delete mesh_; }
  static constexpr std::size_t kPoints = 2000;
  static const io::MeshData& mesh() { return *mesh_; }

 private:
  static io::MeshData* mesh_;
};
io::MeshData* RandomCube::mesh_ = nullptr;

TEST_F(RandomCube, CountsFollowFromSixTetsAndThreeMorePerPoint) {
  EXPECT_EQ(mesh().dim, 3);
  EXPECT_EQ(mesh().vertex_count(), 8 + kPoints);
  EXPECT_EQ(mesh().cell_count(), 6 + 3 * kPoints);
  EXPECT_EQ(mesh().facet_count(), 12u);  // 2 triangles per cube face
  test::expect_consistent(mesh());
}

TEST_F(RandomCube, EveryTetIsPositiveAndTheyFillTheCube) {
  test::expect_positive_cells_filling(mesh(), 8.0);
}

TEST_F(RandomCube, FacetsOnOneTetAreExactlyTheListedOnes) {
  EXPECT_EQ(test::facets_on_one_cell(mesh()), test::listed_facets(mesh()));
}

TEST_F(RandomCube, ListedFacetsTileTheSixFacesOutwardsEachFaceOneClass) {
  test::expect_facets_tile_cube_faces(mesh(), 0.0);
}

TEST_F(RandomCube, CornersOnDistinctModelVerticesPointsOnTheRegion) {
  std::set<io::ModelRef> corner_classes;
  for (std::uint32_t v = 0; v < mesh().vertex_count(); ++v) {
    const io::ModelRef c = mesh().vertex_class[v];
    if (is_corner(point(mesh(), v))) {
      EXPECT_EQ(c.dim, 0);
      corner_classes.insert(c);
    } else {
      ASSERT_TRUE(strictly_inside_cube(point(mesh(), v))) << "vertex " << v;
      EXPECT_EQ(c, (io::ModelRef{3, 1}));
    }
  }
  EXPECT_EQ(corner_classes.size(), 8u);
  for (const auto& c : mesh().cell_class) ASSERT_EQ(c, (io::ModelRef{3, 1}));
}

TEST_F(RandomCube, ModelIsTheCubesVerticesEdgesFacesAndRegion) {
  std::map<int, int> per_dim;
  std::map<io::ModelRef, std::vector<int>> boundary;
  for (const auto& e : mesh().model) {
    ++per_dim[e.ref.dim];
    boundary[e.ref] = e.boundary_tags;
  }
  EXPECT_EQ(per_dim, (std::map<int, int>{{0, 8}, {1, 12}, {2, 6}, {3, 1}}));
  for (const auto& [ref, tags] : boundary) {
    const std::size_t expected[] = {0, 2, 4, 6};
    EXPECT_EQ(tags.size(), expected[ref.dim]) << "(" << ref.dim << ", " << ref.tag << ")";
  }
}

// Each lower line joins two corners one cube edge apart, on the model edge whose boundary is
// the two corners' model vertices; each model face's boundary edges are the lines on its plane.
TEST_F(RandomCube, LowerLinesAreTheCubeEdgesOnTheirModelEdges) {
  std::map<io::ModelRef, std::vector<int>> boundary;
  for (const auto& e : mesh().model) boundary[e.ref] = e.boundary_tags;
  ASSERT_EQ(mesh().lower.size(), 2u);
  const io::LowerElements& lines = mesh().lower[0].dim == 1 ? mesh().lower[0] : mesh().lower[1];
  ASSERT_EQ(lines.classes.size(), 12u);
  std::set<io::ModelRef> edges;
  for (std::size_t k = 0; k < 12; ++k) {
    const std::uint32_t a = lines.vertices[2 * k], b = lines.vertices[2 * k + 1];
    int differing = 0;
    for (int i = 0; i < 3; ++i) differing += point(mesh(), a)[i] != point(mesh(), b)[i];
    EXPECT_EQ(differing, 1);
    std::vector<int> ends = {mesh().vertex_class[a].tag, mesh().vertex_class[b].tag};
    std::sort(ends.begin(), ends.end());
    std::vector<int> model_ends = boundary.at(lines.classes[k]);
    std::sort(model_ends.begin(), model_ends.end());
    EXPECT_EQ(ends, model_ends);
    edges.insert(lines.classes[k]);
  }
  EXPECT_EQ(edges.size(), 12u);
}

TEST_F(RandomCube, ModelFacesAreBoundedByTheEdgesOnTheirPlane) {
  std::map<io::ModelRef, std::vector<int>> boundary;
  for (const auto& e : mesh().model) boundary[e.ref] = e.boundary_tags;
  const io::LowerElements& lines = mesh().lower[0].dim == 1 ? mesh().lower[0] : mesh().lower[1];
  for (std::size_t f = 0; f < mesh().facet_count(); ++f) {
    const int plane = test::cube_face_plane(mesh(), &mesh().facets[3 * f]);
    std::vector<int> on_plane;
    for (std::size_t k = 0; k < 12; ++k) {
      const double* a = point(mesh(), lines.vertices[2 * k]);
      const double* b = point(mesh(), lines.vertices[2 * k + 1]);
      const int axis = plane / 2;
      const double side = plane % 2 == 1 ? 1.0 : -1.0;
      if (a[axis] == side && b[axis] == side) on_plane.push_back(lines.classes[k].tag);
    }
    std::sort(on_plane.begin(), on_plane.end());
    std::vector<int> model = boundary.at(mesh().facet_class[f]);
    std::sort(model.begin(), model.end());
    EXPECT_EQ(on_plane, model) << "facet " << f;
  }
}

TEST(RandomCubeDeterminism, SameSeedSameMeshOtherSeedOtherMesh) {
  const io::MeshData a = random_cube(500, 7), b = random_cube(500, 7), c = random_cube(500, 8);
  EXPECT_EQ(a.xyz, b.xyz);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.facets, b.facets);
  EXPECT_EQ(a.vertex_class, b.vertex_class);
  EXPECT_NE(a.xyz, c.xyz);
  EXPECT_NE(a.cells, c.cells);
}

TEST(RandomCubeSizes, NoPointsGivesKuhnsSixTets) {
  const io::MeshData m = random_cube(0, 1);
  EXPECT_EQ(m.vertex_count(), 8u);
  EXPECT_EQ(m.cell_count(), 6u);
  EXPECT_EQ(test::facets_on_one_cell(m), test::listed_facets(m));
}

TEST(RandomCubeSizes, HundredThousandPoints) {
  const std::size_t n = 100'000;
  const io::MeshData m = random_cube(n, 3);
  EXPECT_EQ(m.cell_count(), 6 + 3 * n);
  EXPECT_EQ(test::facets_on_one_cell(m), test::listed_facets(m));
  for (std::size_t c = 0; c < m.cell_count(); ++c) ASSERT_EQ(test::cell_orientation(m, c), 1);
}

TEST(RandomCubeSizes, RejectsMorePointsThan32BitIndicesHold) {
  EXPECT_THROW(random_cube(std::size_t{1} << 40, 1), std::invalid_argument);
}

// Run by hand for timing: MESHSWAP_CUBE_POINTS=3333332 test_gen
//   --gtest_also_run_disabled_tests --gtest_filter='*DISABLED_Large*'
TEST(RandomCubeSizes, DISABLED_Large) {
  const char* env = std::getenv("MESHSWAP_CUBE_POINTS");
  const std::size_t n = env ? std::stoull(env) : 3'333'332;
  const io::MeshData m = random_cube(n, 1);
  EXPECT_EQ(m.cell_count(), 6 + 3 * n);
  EXPECT_EQ(m.facet_count(), 12u);
}

}  // namespace
}  // namespace meshswap::gen
