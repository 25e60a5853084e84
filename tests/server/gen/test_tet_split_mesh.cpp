#include "gen/tet_split_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "gen/cube_model.hpp"
#include "gen/random_points.hpp"
#include "geometry/predicates.hpp"

namespace meshswap::gen {
namespace {

using Insertion = TetSplitMesh::Insertion;

// The unit corner tet: 0 = origin, 1..3 = unit points on x, y, z.
TetSplitMesh unit_tet() { return {{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 1, 2, 3}, 1}; }

std::array<std::uint32_t, 3> face_vertices(const TetSplitMesh& m, std::uint32_t f) {
  std::array<std::uint32_t, 3> out{};
  unsigned k = 0;
  for (unsigned j = 0; j < 4; ++j) {
    if (j != (f & 3u)) out[k++] = m.vertex(f >> 2, j);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::uint32_t across(const TetSplitMesh& m, std::uint32_t f) { return m.neighbour(f >> 2, f & 3u); }

// Every interior face names its neighbour's matching face back, with the same vertices;
// every tet is positive; boundary_faces() lists exactly the faces without a neighbour.
void expect_valid(const TetSplitMesh& m) {
  const auto faces = static_cast<std::uint32_t>(4 * m.tet_count());
  std::vector<std::uint32_t> boundary;
  for (std::uint32_t f = 0; f < faces; ++f) {
    const std::uint32_t g = across(m, f);
    if (g == TetSplitMesh::kNone) {
      boundary.push_back(f);
      continue;
    }
    ASSERT_LT(g, faces);
    ASSERT_EQ(across(m, g), f) << "face " << f;
    ASSERT_EQ(face_vertices(m, f), face_vertices(m, g)) << "face " << f;
  }
  EXPECT_EQ(m.boundary_faces(), boundary);
  const double* x = m.xyz().data();
  for (std::size_t t = 0; t < m.tet_count(); ++t) {
    const double* c[4];
    for (unsigned j = 0; j < 4; ++j) c[j] = x + 3 * m.vertex(t, j);
    ASSERT_EQ(geom::orient3d(c[0], c[1], c[2], c[3]), 1) << "tet " << t;
  }
}

std::size_t boundary_faces(const TetSplitMesh& m) { return m.boundary_faces().size(); }

TEST(TetSplitMesh, InteriorPointSplitsOneTetIntoFour) {
  TetSplitMesh m = unit_tet();
  const double p[3] = {0.1, 0.2, 0.3};
  EXPECT_EQ(m.insert(p), Insertion::inserted);
  EXPECT_EQ(m.tet_count(), 4u);
  EXPECT_EQ(m.vertex_count(), 5u);
  EXPECT_EQ(boundary_faces(m), 4u);
  for (std::size_t t = 0; t < 4; ++t) {
    int has_p = 0;
    for (unsigned j = 0; j < 4; ++j) has_p += m.vertex(t, j) == 4u;
    EXPECT_EQ(has_p, 1) << "tet " << t;
  }
  expect_valid(m);
}

TEST(TetSplitMesh, PointsOnAFaceAnEdgeOrAVertexLeaveTheMeshAlone) {
  TetSplitMesh m = unit_tet();
  const double on_face[3] = {0.2, 0.2, 0.6}, on_edge[3] = {0.5, 0, 0}, on_vertex[3] = {0, 1, 0};
  const double on_outer_face[3] = {0, 0.3, 0.3};
  for (const double* p : {on_face, on_edge, on_vertex, on_outer_face}) {
    EXPECT_EQ(m.insert(p), Insertion::not_strictly_inside);
  }
  EXPECT_EQ(m.tet_count(), 1u);
  EXPECT_EQ(m.vertex_count(), 4u);
}

TEST(TetSplitMesh, PointOutsideIsReported) {
  TetSplitMesh m = unit_tet();
  const double p[3] = {1, 1, 1};
  EXPECT_EQ(m.insert(p), Insertion::outside);
  EXPECT_EQ(m.tet_count(), 1u);
}

TEST(TetSplitMesh, CubeCentreIsOnKuhnsDiagonalAndRejected) {
  TetSplitMesh m(cube::corner_xyz(), cube::kuhn_tets(), 1);
  EXPECT_EQ(boundary_faces(m), 12u);
  const double centre[3] = {0, 0, 0};
  EXPECT_EQ(m.insert(centre), Insertion::not_strictly_inside);
  const double on_inner_face[3] = {0.5, 0.25, 0.25};  // on the plane y = z, through 0-7
  EXPECT_EQ(m.insert(on_inner_face), Insertion::not_strictly_inside);
  EXPECT_EQ(m.tet_count(), 6u);
}

TEST(TetSplitMesh, ARepeatedPointIsRejected) {
  TetSplitMesh m(cube::corner_xyz(), cube::kuhn_tets(), 1);
  const double p[3] = {0.3, -0.2, 0.1};
  EXPECT_EQ(m.insert(p), Insertion::inserted);
  EXPECT_EQ(m.insert(p), Insertion::not_strictly_inside);
  EXPECT_EQ(m.vertex_count(), 9u);
}

TEST(TetSplitMesh, StaysValidUnderManyRandomSplitsInDrawOrder) {
  TetSplitMesh m(cube::corner_xyz(), cube::kuhn_tets(), 5);
  std::vector<double> xyz;
  RandomPoints(5).draw(3000, xyz);
  for (std::size_t i = 0; i < 3000; ++i) ASSERT_EQ(m.insert(&xyz[3 * i]), Insertion::inserted);
  EXPECT_EQ(m.tet_count(), 6u + 3 * 3000);
  EXPECT_EQ(boundary_faces(m), 12u);
  expect_valid(m);
}

TEST(TetSplitMesh, ReleaseGivesTheTetsAsFlatArrays) {
  TetSplitMesh m = unit_tet();
  const double p[3] = {0.1, 0.2, 0.3};
  ASSERT_EQ(m.insert(p), Insertion::inserted);
  std::vector<std::uint32_t> flat;
  for (std::size_t t = 0; t < 4; ++t) {
    for (unsigned j = 0; j < 4; ++j) flat.push_back(m.vertex(t, j));
  }
  const TetSplitMesh::Arrays a = std::move(m).release();
  EXPECT_EQ(a.tets, flat);
  EXPECT_EQ(a.xyz.size(), 15u);
}

TEST(TetSplitMesh, RejectsANegativeTetAndAFaceOnThreeTets) {
  EXPECT_THROW(TetSplitMesh({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 2, 1, 3}, 1), std::invalid_argument);
  // Three tets on the face (0 1 2): apexes 3 and 4 above, 5 below.
  const std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, 0.1, 1, 0, 0, -1};
  EXPECT_THROW(TetSplitMesh(xyz, {0, 1, 2, 3, 0, 1, 2, 4, 0, 2, 1, 5}, 1), std::invalid_argument);
  EXPECT_THROW(TetSplitMesh(xyz, {0, 1, 2, 9}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace meshswap::gen
