#include "gen/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include "mesh_checks.hpp"

namespace meshswap::gen {
namespace {

using test::point;

double radius(const double* p) { return std::hypot(p[0], p[1]); }

double length(const double* a, const double* b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

// Area between a chord of length l and its arc on a circle of radius r.
double segment_area(double l, double r) {
  const double theta = 2 * std::asin(l / (2 * r));
  return r * r / 2 * (theta - std::sin(theta));
}

const io::PhysicalGroup& group(const io::MeshData& m, const std::string& name) {
  for (const auto& g : m.physicals) {
    if (g.name == name) return g;
  }
  ADD_FAILURE() << "no physical group " << name;
  static const io::PhysicalGroup none;
  return none;
}

// The facets classified on the curves of a physical group.
std::vector<std::size_t> facets_in(const io::MeshData& m, const io::PhysicalGroup& g) {
  const std::set<int> tags(g.entity_tags.begin(), g.entity_tags.end());
  std::vector<std::size_t> out;
  for (std::size_t f = 0; f < m.facet_count(); ++f) {
    if (m.facet_class[f].dim == g.dim && tags.count(m.facet_class[f].tag)) out.push_back(f);
  }
  return out;
}

long double total_area(const io::MeshData& m) {
  long double area = 0;
  for (std::size_t c = 0; c < m.cell_count(); ++c) area += test::cell_measure(m, c);
  return area;
}

// Facts every 2D shape satisfies: planar, CCW, boundary edges exactly the listed facets, each
// directed with its triangle on the left, one region.
void expect_shape_basics(const io::MeshData& m) {
  ASSERT_EQ(m.dim, 2);
  test::expect_consistent(m);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) ASSERT_EQ(m.xyz[3 * v + 2], 0.0);
  for (std::size_t c = 0; c < m.cell_count(); ++c) ASSERT_EQ(test::cell_orientation(m, c), 1) << c;
  EXPECT_EQ(test::facets_on_one_cell(m), test::listed_facets(m));
  std::set<std::pair<std::uint32_t, std::uint32_t>> ccw_edges;
  for (std::size_t c = 0; c < m.cell_count(); ++c) {
    for (std::size_t j = 0; j < 3; ++j) ccw_edges.insert({m.cells[3 * c + j], m.cells[3 * c + (j + 1) % 3]});
  }
  for (std::size_t f = 0; f < m.facet_count(); ++f) {
    EXPECT_TRUE(ccw_edges.count({m.facets[2 * f], m.facets[2 * f + 1]})) << "facet " << f;
  }
  EXPECT_EQ(std::set<io::ModelRef>(m.cell_class.begin(), m.cell_class.end()).size(), 1u);
}

// Vertices on curves lie on the geometry, interior vertices strictly inside it.
void expect_vertices_on_curves(const io::MeshData& m, const io::PhysicalGroup& circle, double r) {
  const std::set<int> circle_tags(circle.entity_tags.begin(), circle.entity_tags.end());
  for (std::uint32_t v = 0; v < m.vertex_count(); ++v) {
    const io::ModelRef c = m.vertex_class[v];
    const double off = std::abs(radius(point(m, v)) - r);
    if (c.dim == 1 && circle_tags.count(c.tag)) {
      EXPECT_LT(off, 1e-12) << "vertex " << v;
    }
    if (c.dim == 2) {
      EXPECT_GT(off, 1e-6) << "vertex " << v;
    }
  }
}

class HoleMesh : public testing::Test {
 protected:
  static void SetUpTestSuite() { mesh_ = new io::MeshData(hole_mesh(1)); }
  static void TearDownTestSuite() { delete mesh_; }
  static const io::MeshData& mesh() { return *mesh_; }

 private:
  static io::MeshData* mesh_;
};
io::MeshData* HoleMesh::mesh_ = nullptr;

TEST_F(HoleMesh, AboutFortyThreeHundredGoodTriangles) {
  EXPECT_GE(mesh().cell_count(), 4085u);
  EXPECT_LE(mesh().cell_count(), 4515u);
  expect_shape_basics(mesh());
}

// The mesh is the square minus the polygon inscribed in the hole's circle: its area falls
// short of 4 - pi r^2 by nothing, and exceeds it by the circular segments cut off by the hole's
// edges.
TEST_F(HoleMesh, AreaIsTheSquareMinusTheInscribedHolePolygon) {
  double segments = 0;
  for (const std::size_t f : facets_in(mesh(), group(mesh(), "hole"))) {
    segments += segment_area(length(point(mesh(), mesh().facets[2 * f]), point(mesh(), mesh().facets[2 * f + 1])), kHoleRadius);
  }
  const double analytic = 4 - std::numbers::pi * kHoleRadius * kHoleRadius;
  EXPECT_GT(segments, 0);
  EXPECT_NEAR(static_cast<double>(total_area(mesh())), analytic + segments, 1e-10);
}

TEST_F(HoleMesh, HoleEdgesOnTheCircleOuterEdgesOnTheSquareSides) {
  const auto hole = facets_in(mesh(), group(mesh(), "hole"));
  const auto outer = facets_in(mesh(), group(mesh(), "outer"));
  EXPECT_EQ(hole.size() + outer.size(), mesh().facet_count());
  EXPECT_GT(hole.size(), 30u);
  for (const std::size_t f : hole) {
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(radius(point(mesh(), mesh().facets[2 * f + k])), kHoleRadius, 1e-12);
  }
  std::map<int, std::set<std::pair<int, double>>> sides_of_curve;  // (axis, value) per curve
  for (const std::size_t f : outer) {
    const double* a = point(mesh(), mesh().facets[2 * f]);
    const double* b = point(mesh(), mesh().facets[2 * f + 1]);
    const int axis = a[0] == b[0] ? 0 : 1;
    EXPECT_EQ(a[axis], b[axis]);
    EXPECT_EQ(std::abs(a[axis]), kHoleHalfSide);
    sides_of_curve[mesh().facet_class[f].tag].insert({axis, a[axis]});
  }
  EXPECT_EQ(sides_of_curve.size(), 4u);
  for (const auto& [curve, sides] : sides_of_curve) EXPECT_EQ(sides.size(), 1u) << "curve " << curve;
  expect_vertices_on_curves(mesh(), group(mesh(), "hole"), kHoleRadius);
}

TEST_F(HoleMesh, ModelSurfaceBoundedByFourSidesAndTheCircle) {
  const io::PhysicalGroup& domain = group(mesh(), "domain");
  ASSERT_EQ(domain.entity_tags.size(), 1u);
  EXPECT_EQ(mesh().cell_class[0], (io::ModelRef{2, domain.entity_tags[0]}));
  std::set<int> curves;
  for (const char* name : {"outer", "hole"}) {
    for (const int tag : group(mesh(), name).entity_tags) curves.insert(tag);
  }
  for (const auto& e : mesh().model) {
    const std::set<int> boundary(e.boundary_tags.begin(), e.boundary_tags.end());
    if (e.ref.dim == 2) {
      EXPECT_EQ(boundary, curves);
    }
    if (e.ref.dim == 1) {
      EXPECT_FALSE(boundary.empty());
    }
  }
  EXPECT_EQ(curves.size(), 5u);
}

TEST(HoleMeshSeed, SameSeedSameMesh) {
  const io::MeshData a = hole_mesh(3), b = hole_mesh(3);
  EXPECT_EQ(a.xyz, b.xyz);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.facets, b.facets);
}

class CircleMesh : public testing::Test {
 protected:
  static void SetUpTestSuite() { mesh_ = new io::MeshData(circle_mesh(1)); }
  static void TearDownTestSuite() { delete mesh_; }
  static const io::MeshData& mesh() { return *mesh_; }

 private:
  static io::MeshData* mesh_;
};
io::MeshData* CircleMesh::mesh_ = nullptr;

TEST_F(CircleMesh, AboutFourteenThousandFiveHundredGoodTriangles) {
  EXPECT_GE(mesh().cell_count(), 13775u);
  EXPECT_LE(mesh().cell_count(), 15225u);
  expect_shape_basics(mesh());
}

TEST_F(CircleMesh, AreaIsTheInscribedPolygon) {
  const auto outer = facets_in(mesh(), group(mesh(), "outer"));
  EXPECT_EQ(outer.size(), mesh().facet_count());
  double segments = 0;
  for (const std::size_t f : outer) {
    segments += segment_area(length(point(mesh(), mesh().facets[2 * f]), point(mesh(), mesh().facets[2 * f + 1])), kCircleRadius);
  }
  EXPECT_GT(segments, 0);
  EXPECT_NEAR(static_cast<double>(total_area(mesh())), std::numbers::pi * kCircleRadius * kCircleRadius - segments, 1e-10);
}

TEST(CircleMeshSeed, SameSeedSameMesh) {
  const io::MeshData a = circle_mesh(5), b = circle_mesh(5);
  EXPECT_EQ(a.xyz, b.xyz);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.facets, b.facets);
}

TEST_F(CircleMesh, BoundaryOnTheCircle) {
  for (std::size_t f = 0; f < mesh().facet_count(); ++f) {
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(radius(point(mesh(), mesh().facets[2 * f + k])), kCircleRadius, 1e-12);
  }
  expect_vertices_on_curves(mesh(), group(mesh(), "outer"), kCircleRadius);
}

}  // namespace
}  // namespace meshswap::gen
