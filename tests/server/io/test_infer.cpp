// infer_boundary_classification on meshes whose model is known by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {

std::size_t entities_of_dim(const MeshData& m, int dim) {
  return static_cast<std::size_t>(std::count_if(m.model.begin(), m.model.end(), [&](const ModelEntity& e) { return e.ref.dim == dim; }));
}

const ModelEntity& entity(const MeshData& m, ModelRef r) {
  return *std::find_if(m.model.begin(), m.model.end(), [&](const ModelEntity& e) { return e.ref == r; });
}

/// Number of coordinates of vertex v on the boundary of the box [0,n]^3 (n per axis).
int on_box_boundary(const MeshData& m, std::size_t v, const int n[3]) {
  int count = 0;
  for (int a = 0; a < 3; ++a) count += m.xyz[3 * v + a] == 0.0 || m.xyz[3 * v + a] == n[a];
  return count;
}

/// Signed volume x 6 of (facet f, point p).
long double facet_side(const MeshData& m, std::size_t f, const double p[3]) {
  MeshData t;
  t.dim = 3;
  for (int k = 0; k < 3; ++k) t.xyz.insert(t.xyz.end(), &m.xyz[3 * m.facets[3 * f + k]], &m.xyz[3 * m.facets[3 * f + k]] + 3);
  t.xyz.insert(t.xyz.end(), p, p + 3);
  t.cells = {0, 1, 2, 3};
  return test::signed_measure(t, 0);
}

TEST(IoInfer, CubeHasSixFacesTwelveEdgesEightCorners) {
  MeshData m = test::kuhn_box(2, 2, 2);
  infer_boundary_classification(m);
  EXPECT_NO_THROW(validate_mesh_data(m, "inferred"));
  EXPECT_EQ(entities_of_dim(m, 2), 6u);
  EXPECT_EQ(entities_of_dim(m, 1), 12u);
  EXPECT_EQ(entities_of_dim(m, 0), 8u);
  EXPECT_EQ(m.facet_count(), 6u * 4 * 2);  // 6 sides x 4 unit squares x 2 triangles
  const int n[3] = {2, 2, 2};
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    EXPECT_EQ(m.vertex_class[v].dim, 3 - on_box_boundary(m, v, n)) << "vertex " << v;
  EXPECT_EQ(entity(m, {3, 1}).boundary_tags.size(), 6u);
  for (int f = 1; f <= 6; ++f) EXPECT_EQ(entity(m, {2, f}).boundary_tags.size(), 4u) << "face " << f;
  for (int e = 1; e <= 12; ++e) EXPECT_EQ(entity(m, {1, e}).boundary_tags.size(), 2u) << "edge " << e;
  ASSERT_EQ(m.lower.size(), 2u);
  EXPECT_EQ(m.lower[0].dim, 0);
  EXPECT_EQ(m.lower[0].classes.size(), 8u);
  EXPECT_EQ(m.lower[1].dim, 1);
  EXPECT_EQ(m.lower[1].classes.size(), 24u);  // 12 cube edges x 2 segments
}

TEST(IoInfer, FacetsPointOutwardAndEachFaceIsOnePlane) {
  MeshData m = test::kuhn_box(2, 2, 2);
  infer_boundary_classification(m);
  const double centre[3] = {1, 1, 1};
  std::map<int, std::set<std::pair<int, double>>> planes;  // face -> {(axis, value) shared by its vertices}
  for (std::size_t f = 0; f < m.facet_count(); ++f) {
    EXPECT_LT(facet_side(m, f, centre), 0) << "facet " << f << " faces inward";
    std::set<std::pair<int, double>> common;
    for (int a = 0; a < 3; ++a) {
      const double x = m.xyz[3 * m.facets[3 * f] + a];
      if (x == m.xyz[3 * m.facets[3 * f + 1] + a] && x == m.xyz[3 * m.facets[3 * f + 2] + a]) common.insert({a, x});
    }
    ASSERT_EQ(common.size(), 1u);
    planes[m.facet_class[f].tag].insert(*common.begin());
  }
  EXPECT_EQ(planes.size(), 6u);
  for (const auto& [face, plane] : planes) EXPECT_EQ(plane.size(), 1u) << "face " << face << " spans planes";
}

TEST(IoInfer, TwoRegionsMeetAtAnInterfaceFace) {
  MeshData m = test::kuhn_box(1, 1, 2);  // cells 0-5 in z < 1, cells 6-11 in z > 1
  m.model.push_back({{3, 2}, "upper", {}});
  for (std::size_t c = 6; c < 12; ++c) m.cell_class[c] = {3, 2};
  infer_boundary_classification(m);
  EXPECT_NO_THROW(validate_mesh_data(m, "inferred"));
  EXPECT_EQ(entities_of_dim(m, 2), 11u);  // 5 outer sides per region + the interface
  EXPECT_EQ(entities_of_dim(m, 1), 20u);  // 4 bottom, 4 top, 4 + 4 vertical, 4 around z = 1
  EXPECT_EQ(entities_of_dim(m, 0), 12u);  // every vertex of the two cubes is a corner
  EXPECT_EQ(m.facet_count(), 22u);        // 10 outer unit squares + 1 interface, 2 triangles each
  EXPECT_EQ(entity(m, {3, 2}).name, "upper");
  EXPECT_EQ(entity(m, {3, 1}).boundary_tags.size(), 6u);
  EXPECT_EQ(entity(m, {3, 2}).boundary_tags.size(), 6u);
}

TEST(IoInfer, UnclassifiedCellsBecomeOneRegion) {
  MeshData m = test::kuhn_cube();
  m.model.clear();
  m.cell_class.assign(m.cell_count(), {3, 9});
  infer_boundary_classification(m);
  EXPECT_NO_THROW(validate_mesh_data(m, "inferred"));
  for (const auto& r : m.cell_class) EXPECT_EQ(r, (ModelRef{3, 1}));
  EXPECT_EQ(entities_of_dim(m, 2), 6u);
}

/// A polygon of n sides around the origin (radius 1), fanned from a centre vertex 0.
MeshData polygon(int n) {
  MeshData m;
  m.dim = 2;
  m.xyz = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    m.xyz.insert(m.xyz.end(), {std::cos(t), std::sin(t), 0.0});
  }
  for (int i = 0; i < n; ++i)
    m.cells.insert(m.cells.end(), {0u, static_cast<std::uint32_t>(1 + i), static_cast<std::uint32_t>(1 + (i + 1) % n)});
  m.vertex_class.assign(m.vertex_count(), {2, 1});
  m.cell_class.assign(m.cell_count(), {2, 1});
  m.model.push_back({{2, 1}, "", {}});
  return m;
}

TEST(IoInfer, SquareIn2DHasFourCurvesAndFourCorners) {
  MeshData m = test::classified_square();
  m.facets.clear();
  m.facet_class.clear();
  m.lower.clear();
  m.physicals.clear();
  infer_boundary_classification(m);
  EXPECT_NO_THROW(validate_mesh_data(m, "inferred"));
  EXPECT_EQ(entities_of_dim(m, 1), 4u);
  EXPECT_EQ(entities_of_dim(m, 0), 4u);
  for (const auto& r : m.vertex_class) EXPECT_EQ(r.dim, 0);
}

TEST(IoInfer, FinePolygonIsOneClosedCurve) {
  // 13 sides: neighbouring edges turn by 360/13 = 27.7 degrees, under the tolerance.
  ASSERT_LT(360.0 / 13, kFlatnessToleranceDegrees);
  MeshData m = polygon(13);
  infer_boundary_classification(m);
  EXPECT_NO_THROW(validate_mesh_data(m, "inferred"));
  EXPECT_EQ(entities_of_dim(m, 1), 1u);
  EXPECT_EQ(entities_of_dim(m, 0), 0u);
  EXPECT_EQ(m.vertex_class[0], (ModelRef{2, 1}));
  for (std::size_t v = 1; v < m.vertex_count(); ++v) EXPECT_EQ(m.vertex_class[v], (ModelRef{1, 1}));
}

TEST(IoInfer, CoarsePolygonHasOneCurvePerSide) {
  // 11 sides: turns of 32.7 degrees, over the tolerance.
  ASSERT_GT(360.0 / 11, kFlatnessToleranceDegrees);
  MeshData m = polygon(11);
  infer_boundary_classification(m);
  EXPECT_NO_THROW(validate_mesh_data(m, "inferred"));
  EXPECT_EQ(entities_of_dim(m, 1), 11u);
  EXPECT_EQ(entities_of_dim(m, 0), 11u);
  for (int c = 1; c <= 11; ++c) EXPECT_EQ(entity(m, {1, c}).boundary_tags.size(), 2u);
}

TEST(IoInfer, PhysicalGroupsBelowTheCellsAreDropped) {
  MeshData m = test::kuhn_cube();
  m.physicals = {{2, 5, "old faces", {1}}, {3, 6, "solid", {1}}};
  infer_boundary_classification(m);
  ASSERT_EQ(m.physicals.size(), 1u);
  EXPECT_EQ(m.physicals[0].name, "solid");
}

TEST(IoInfer, TheTagsFollowTheVerticesNotTheOrderOfTheCells) {
  // A swap reorders the cells but keeps the boundary: the inference of the result must give
  // the same facets, faces, edges and corners, so that a file of it (whose facets a .msh 4.1
  // writer may leave out) reads back with the tags it was written with.
  MeshData m = test::kuhn_box(2, 2, 2);
  MeshData reversed = m;
  const std::size_t cells = m.cell_count();
  for (std::size_t c = 0; c < cells; ++c)
    std::copy_n(&m.cells[4 * (cells - 1 - c)], 4, &reversed.cells[4 * c]);
  infer_boundary_classification(m);
  infer_boundary_classification(reversed);
  EXPECT_EQ(reversed.facets, m.facets);
  EXPECT_EQ(reversed.facet_class, m.facet_class);
  EXPECT_EQ(reversed.vertex_class, m.vertex_class);
  ASSERT_EQ(reversed.lower.size(), m.lower.size());
  for (std::size_t i = 0; i < m.lower.size(); ++i) EXPECT_EQ(reversed.lower[i].classes, m.lower[i].classes);
  for (const auto& e : m.model) EXPECT_EQ(e.inferred, e.ref.dim < 3) << "only the entities below the cells are made";
}

}  // namespace
}  // namespace meshswap::io
