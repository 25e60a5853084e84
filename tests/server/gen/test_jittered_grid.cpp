#include "gen/jittered_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "db/convert.hpp"
#include "geometry/predicates.hpp"
#include "io/infer_classification.hpp"
#include "io/validate_mesh_data.hpp"
#include "mesh_checks.hpp"

namespace meshswap::gen {
namespace {

using test::point;

// How many coordinates of p are exactly -1 or +1: 3 at a corner, 2 on an edge, 1 on a face.
int coordinates_on_boundary(const double* p) {
  return (std::abs(p[0]) == 1) + (std::abs(p[1]) == 1) + (std::abs(p[2]) == 1);
}

const io::LowerElements& lower_of_dim(const io::MeshData& mesh, int dim) {
  for (const auto& group : mesh.lower) {
    if (group.dim == dim) return group;
  }
  ADD_FAILURE() << "no lower elements of dimension " << dim;
  return mesh.lower.front();
}

// 13^3 = 2197 points: round(cbrt) = 13, so k = 12 small cubes per axis.
class JitteredGrid : public testing::Test {
 protected:
  static void SetUpTestSuite() { mesh_ = new io::MeshData(jittered_grid_cube(kPoints, 42)); }
  static void TearDownTestSuite() { delete mesh_; }
  static constexpr std::size_t kPoints = 2197;
  static constexpr std::size_t k = 12;
  static const io::MeshData& mesh() { return *mesh_; }
  // Grid point (i, j, l) of vertex v, from the documented vertex order (x fastest).
  static std::array<std::size_t, 3> grid_point(std::uint32_t v) {
    return {v % (k + 1), v / (k + 1) % (k + 1), v / ((k + 1) * (k + 1))};
  }

 private:
  static io::MeshData* mesh_;
};
io::MeshData* JitteredGrid::mesh_ = nullptr;

TEST_F(JitteredGrid, CountsFollowFromTheGrid) {
  EXPECT_EQ(mesh().dim, 3);
  EXPECT_EQ(mesh().vertex_count(), (k + 1) * (k + 1) * (k + 1));
  EXPECT_EQ(mesh().cell_count(), 6 * k * k * k);
  EXPECT_EQ(mesh().facet_count(), 12 * k * k);  // 2 triangles per square, k^2 squares per face
  test::expect_consistent(mesh());
}

TEST_F(JitteredGrid, EveryTetIsStrictlyPositiveAndTheyFillTheCube) {
  test::expect_positive_cells_filling(mesh(), 8.0);
}

// Conforming: every triangle of a tet is on one tet (then it is listed) or on exactly two.
TEST_F(JitteredGrid, EveryInteriorTriangleIsSharedByExactlyTwoTets) {
  std::map<std::array<std::uint32_t, 3>, int> uses;
  for (std::size_t c = 0; c < mesh().cell_count(); ++c) {
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::uint32_t, 3> f{};
      int n = 0;
      for (int j = 0; j < 4; ++j) {
        if (j != skip) f[static_cast<std::size_t>(n++)] = mesh().cells[4 * c + static_cast<std::size_t>(j)];
      }
      std::sort(f.begin(), f.end());
      ++uses[f];
    }
  }
  std::size_t once = 0, twice = 0;
  for (const auto& [f, n] : uses) {
    ASSERT_LE(n, 2);
    (n == 1 ? once : twice) += 1;
  }
  EXPECT_EQ(once, 12 * k * k);
  EXPECT_EQ(twice, (24 * k * k * k - 12 * k * k) / 2);
  EXPECT_EQ(test::facets_on_one_cell(mesh()), test::listed_facets(mesh()));
}

TEST_F(JitteredGrid, ValidatesAndConvertsIntoAValidDatabase) {
  EXPECT_NO_THROW(io::validate_mesh_data(mesh(), "jittered grid"));
  const db::MeshDb db = db::from_mesh_data(mesh());
  const std::vector<std::string> problems = db.problems();
  EXPECT_TRUE(problems.empty()) << "first problem: " << (problems.empty() ? "" : problems.front());
  EXPECT_EQ(db.cell_slots().live_count(), mesh().cell_count());
}

TEST_F(JitteredGrid, ListedFacetsTileTheSixFacesOutwardsEachFaceOneClass) {
  test::expect_facets_tile_cube_faces(mesh(), 1e-12);
}

// A vertex with 3, 2, 1 or 0 coordinates at +-1 is on a model vertex, edge, face or the region.
TEST_F(JitteredGrid, VerticesAreOnTheLowestModelEntityHoldingThem) {
  std::map<io::ModelRef, std::set<int>> planes_of_class;  // the planes x_a = +-1 its vertices are on
  for (std::uint32_t v = 0; v < mesh().vertex_count(); ++v) {
    const double* p = point(mesh(), v);
    const io::ModelRef c = mesh().vertex_class[v];
    ASSERT_EQ(c.dim, 3 - coordinates_on_boundary(p)) << "vertex " << v;
    std::set<int> planes;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(p[a]) == 1) planes.insert(2 * a + (p[a] > 0));
    }
    if (!planes_of_class.count(c)) planes_of_class[c] = planes;
    EXPECT_EQ(planes_of_class[c], planes) << "vertex " << v << ": one class, two places";
  }
  std::map<int, int> per_dim;
  for (const auto& [c, planes] : planes_of_class) ++per_dim[c.dim];
  EXPECT_EQ(per_dim, (std::map<int, int>{{0, 8}, {1, 12}, {2, 6}, {3, 1}}));
  for (const auto& c : mesh().cell_class) ASSERT_EQ(c, (io::ModelRef{3, 1}));
}

// The classification agrees with the one inferred from the cells alone (tags aside): the same
// dimension for every vertex and facet, and one inferred entity for each of ours.
TEST_F(JitteredGrid, ClassificationAgreesWithTheInferredOne) {
  io::MeshData inferred = mesh();
  inferred.facets.clear();
  inferred.facet_class.clear();
  inferred.lower.clear();
  inferred.physicals.clear();
  std::erase_if(inferred.model, [](const io::ModelEntity& e) { return e.ref.dim < 3; });
  io::infer_boundary_classification(inferred);
  std::map<io::ModelRef, io::ModelRef> ours_to_inferred;
  for (std::uint32_t v = 0; v < mesh().vertex_count(); ++v) {
    const auto it = ours_to_inferred.emplace(mesh().vertex_class[v], inferred.vertex_class[v]).first;
    EXPECT_EQ(it->second, inferred.vertex_class[v]) << "vertex " << v;
    EXPECT_EQ(mesh().vertex_class[v].dim, inferred.vertex_class[v].dim) << "vertex " << v;
  }
  std::set<io::ModelRef> images;
  for (const auto& [ours, theirs] : ours_to_inferred) images.insert(theirs);
  EXPECT_EQ(images.size(), ours_to_inferred.size());
  EXPECT_EQ(test::listed_facets(inferred), test::listed_facets(mesh()));
}

// The 12 cube edges as k segments each: every line joins two neighbours on one cube edge, the
// lines of one class run from corner to corner (total length 2), and a line's class is its
// non-corner end's class; the points are the 8 corners, on their vertices' classes.
TEST_F(JitteredGrid, LowerLinesAreTheCubeEdgesInKSegmentsEach) {
  ASSERT_EQ(mesh().lower.size(), 2u);
  const io::LowerElements& lines = lower_of_dim(mesh(), 1);
  const io::LowerElements& points = lower_of_dim(mesh(), 0);
  ASSERT_EQ(lines.classes.size(), 12 * k);
  std::map<io::ModelRef, double> length;
  for (std::size_t n = 0; n < lines.classes.size(); ++n) {
    const std::uint32_t a = lines.vertices[2 * n], b = lines.vertices[2 * n + 1];
    ASSERT_TRUE(coordinates_on_boundary(point(mesh(), a)) >= 2 && coordinates_on_boundary(point(mesh(), b)) >= 2)
        << "line " << n << " is not on a cube edge";
    int differing = 0;
    for (int i = 0; i < 3; ++i) differing += point(mesh(), a)[i] != point(mesh(), b)[i];
    EXPECT_EQ(differing, 1) << "line " << n;
    for (const std::uint32_t end : {a, b}) {
      if (mesh().vertex_class[end].dim == 1) {
        EXPECT_EQ(mesh().vertex_class[end], lines.classes[n]) << "line " << n;
      }
    }
    double d = 0;
    for (int i = 0; i < 3; ++i) d += std::abs(point(mesh(), a)[i] - point(mesh(), b)[i]);
    length[lines.classes[n]] += d;
  }
  EXPECT_EQ(length.size(), 12u);
  for (const auto& [c, total] : length) {
    EXPECT_EQ(c.dim, 1);
    EXPECT_NEAR(total, 2.0, 1e-12) << "edge " << c.tag;
  }
  ASSERT_EQ(points.classes.size(), 8u);
  std::set<io::ModelRef> corners;
  for (std::size_t n = 0; n < 8; ++n) {
    EXPECT_EQ(coordinates_on_boundary(point(mesh(), points.vertices[n])), 3);
    EXPECT_EQ(points.classes[n], mesh().vertex_class[points.vertices[n]]);
    corners.insert(points.classes[n]);
  }
  EXPECT_EQ(corners.size(), 8u);
}

// Each model face's boundary is the model edges of the lines on its plane; each model edge's
// is the model vertices of the two corners its lines reach.
TEST_F(JitteredGrid, ModelBoundariesAreTheEntitiesTheMeshPutsThere) {
  std::map<io::ModelRef, std::vector<int>> boundary;
  for (const auto& e : mesh().model) boundary[e.ref] = e.boundary_tags;
  const io::LowerElements& lines = lower_of_dim(mesh(), 1);
  std::map<io::ModelRef, std::set<int>> edges_of_face, corners_of_edge;
  for (std::size_t f = 0; f < mesh().facet_count(); ++f) {
    const int plane = test::cube_face_plane(mesh(), &mesh().facets[3 * f]);
    const int axis = plane / 2;
    const double side = plane % 2 == 1 ? 1.0 : -1.0;
    for (std::size_t n = 0; n < lines.classes.size(); ++n) {
      const double* a = point(mesh(), lines.vertices[2 * n]);
      const double* b = point(mesh(), lines.vertices[2 * n + 1]);
      if (a[axis] == side && b[axis] == side) edges_of_face[mesh().facet_class[f]].insert(lines.classes[n].tag);
    }
  }
  for (std::size_t n = 0; n < lines.classes.size(); ++n) {
    for (int end = 0; end < 2; ++end) {
      const io::ModelRef c = mesh().vertex_class[lines.vertices[2 * n + static_cast<std::size_t>(end)]];
      if (c.dim == 0) corners_of_edge[lines.classes[n]].insert(c.tag);
    }
  }
  ASSERT_EQ(edges_of_face.size(), 6u);
  ASSERT_EQ(corners_of_edge.size(), 12u);
  for (const auto& group : {edges_of_face, corners_of_edge}) {
    for (const auto& [ref, tags] : group) {
      const std::vector<int>& model = boundary.at(ref);
      EXPECT_EQ(tags, std::set<int>(model.begin(), model.end())) << "(" << ref.dim << ", " << ref.tag << ")";
    }
  }
}

// Boundary vertices are exactly where the grid puts them (to the last bit or so); interior ones
// are off it by at most 0.4 h per coordinate, and nearly all of them moved.
TEST_F(JitteredGrid, BoundaryVerticesStayOnTheGridInteriorOnesMove) {
  const double h = 2.0 / k;
  std::size_t interior = 0, moved = 0;
  double largest = 0;
  for (std::uint32_t v = 0; v < mesh().vertex_count(); ++v) {
    const auto g = grid_point(v);
    const double* p = point(mesh(), v);
    const bool inside = std::all_of(g.begin(), g.end(), [](std::size_t i) { return i > 0 && i < k; });
    double off = 0;
    for (int a = 0; a < 3; ++a) {
      const double grid = -1 + static_cast<double>(g[static_cast<std::size_t>(a)]) * h;
      off = std::max(off, std::abs(p[a] - grid));
      if (!inside && (g[static_cast<std::size_t>(a)] == 0 || g[static_cast<std::size_t>(a)] == k)) {
        EXPECT_EQ(p[a], g[static_cast<std::size_t>(a)] == 0 ? -1.0 : 1.0) << "vertex " << v;
      }
    }
    if (!inside) {
      EXPECT_LE(off, 1e-15) << "boundary vertex " << v << " moved";
      continue;
    }
    ++interior;
    EXPECT_LE(off, 0.4 * h * (1 + 1e-12)) << "vertex " << v;
    if (off > 1e-12) ++moved;
    largest = std::max(largest, off);
  }
  ASSERT_EQ(interior, (k - 1) * (k - 1) * (k - 1));
  EXPECT_GT(static_cast<double>(moved) / static_cast<double>(interior), 0.98) << moved << " of " << interior;
  EXPECT_GT(largest, 0.35 * h);  // the displacements use their range
}

TEST(JitteredGridDeterminism, SameSeedSameMeshOtherSeedOtherPositions) {
  const io::MeshData a = jittered_grid_cube(1000, 7), b = jittered_grid_cube(1000, 7), c = jittered_grid_cube(1000, 8);
  EXPECT_EQ(a.xyz, b.xyz);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.facets, b.facets);
  EXPECT_EQ(a.vertex_class, b.vertex_class);
  EXPECT_NE(a.xyz, c.xyz);
  EXPECT_EQ(a.cells, c.cells);  // the connectivity is the grid's, whatever the seed
}

// k = max(1, round(cbrt(points)) - 1): 42 is below 3.5^3 = 42.875, 43 above.
TEST(JitteredGridSizes, VerticesAreTheRoundedCubeRootCubed) {
  const std::vector<std::pair<std::size_t, std::size_t>> points_and_k = {
      {0, 1}, {1, 1}, {8, 1}, {26, 2}, {27, 2}, {42, 2}, {43, 3}, {1000, 9}, {20000, 26}};
  for (const auto& [points, expected_k] : points_and_k) {
    const io::MeshData m = jittered_grid_cube(points, 1);
    EXPECT_EQ(m.vertex_count(), (expected_k + 1) * (expected_k + 1) * (expected_k + 1)) << points << " points";
    EXPECT_EQ(m.cell_count(), 6 * expected_k * expected_k * expected_k) << points << " points";
    EXPECT_EQ(m.facet_count(), 12 * expected_k * expected_k) << points << " points";
  }
}

TEST(JitteredGridSizes, OneCubeIsKuhnsSixTetsWithNothingMoved) {
  const io::MeshData m = jittered_grid_cube(0, 1);
  ASSERT_EQ(m.vertex_count(), 8u);
  for (const double x : m.xyz) EXPECT_EQ(std::abs(x), 1.0);
  EXPECT_EQ(m.cell_count(), 6u);
  EXPECT_EQ(test::facets_on_one_cell(m), test::listed_facets(m));
  EXPECT_NO_THROW(io::validate_mesh_data(m, "one cube"));
}

TEST(JitteredGridSizes, AQuarterMillionTetsArePositiveAndValid) {
  const io::MeshData m = jittered_grid_cube(36 * 36 * 36, 3);  // k = 35
  EXPECT_EQ(m.cell_count(), std::size_t{6} * 35 * 35 * 35);
  for (std::size_t c = 0; c < m.cell_count(); ++c) ASSERT_EQ(test::cell_orientation(m, c), 1) << "tet " << c;
  EXPECT_NO_THROW(io::validate_mesh_data(m, "jittered grid"));
}

// round(cbrt(n)) = 565 from n = 564.5^3 = 179883711.1...: k = 564, 6 k^3 > 2^30 - 1 tets.
TEST(JitteredGridSizes, RejectsMorePointsThan32BitIndicesHold) {
  EXPECT_THROW(jittered_grid_cube(179'883'712, 1), std::invalid_argument);
  EXPECT_THROW(jittered_grid_cube(std::size_t{1} << 40, 1), std::invalid_argument);
}

}  // namespace
}  // namespace meshswap::gen
