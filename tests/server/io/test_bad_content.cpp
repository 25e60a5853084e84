// Files that parse but whose mesh breaks an invariant of mesh_data.hpp (written here as msh
// 2.2 text, without checks), and inverted cells, which are repaired and counted.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {

using test::expect_read_error;

/// A mesh with the given vertices and cells, every cell on entity tag 1, no facets.
MeshData raw_mesh(int dim, std::vector<double> xyz, std::vector<std::uint32_t> cells) {
  MeshData m;
  m.dim = dim;
  m.xyz.assign(xyz.begin(), xyz.end());
  m.cells = std::move(cells);
  m.cell_class.assign(m.cell_count(), {dim, 1});
  m.vertex_class.assign(m.vertex_count(), {dim, 1});
  return m;
}

/// The unit tet (0,0,0) (1,0,0) (0,1,0) (0,0,1), positively oriented, plus `extra` vertices.
MeshData unit_tet(std::vector<double> extra = {}) {
  std::vector<double> xyz{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  xyz.insert(xyz.end(), extra.begin(), extra.end());
  return raw_mesh(3, xyz, {0, 1, 2, 3});
}

class IoBadContent : public ::testing::Test {
 protected:
  std::filesystem::path save(const MeshData& m, const std::string& name = "bad.msh") {
    test::write_text(dir / name, test::msh22_text(m));
    return dir / name;
  }
  std::filesystem::path save_text(const std::string& text, const std::string& name = "bad.msh") {
    test::write_text(dir / name, text);
    return dir / name;
  }
  test::ScratchDir dir;
};

constexpr const char* kTetNodes =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n";

TEST_F(IoBadContent, NoElementsAtAll) {
  expect_read_error(save_text(std::string(kTetNodes) + "$Elements\n0\n$EndElements\n"), {"empty mesh", "no cells"});
}

TEST_F(IoBadContent, OnlyLines) {
  expect_read_error(save_text(std::string(kTetNodes) + "$Elements\n1\n1 1 2 0 1 1 2\n$EndElements\n"), {"empty mesh"});
}

TEST_F(IoBadContent, NanCoordinate) {
  MeshData m = unit_tet();
  m.xyz[3 * 2 + 1] = std::numeric_limits<double>::quiet_NaN();
  expect_read_error(save(m), {"vertex 2 has a non-finite coordinate", "nan"});
}

TEST_F(IoBadContent, InfiniteCoordinate) {
  MeshData m = unit_tet();
  m.xyz[3 * 3 + 2] = -std::numeric_limits<double>::infinity();
  expect_read_error(save(m), {"vertex 3 has a non-finite coordinate", "-inf"});
}

TEST_F(IoBadContent, CoordinatesTheMeasuresCannotTakeAreRefusedNotMeasuredWrongly) {
  // Near 1e308 a sine's products overflow (the statistics printed a minimum dihedral of inf);
  // near 1e-300 they underflow (a cube's six sides were one flat face). Both are refused, with
  // the range meshswap takes. Just inside it, the tet reads with its six sides told apart.
  for (const double scale : {1e300, 1e-300, 1e31, 1e-31}) {
    SCOPED_TRACE(scale);
    MeshData m = unit_tet();
    for (double& x : m.xyz) x *= scale;
    expect_read_error(save(m), {scale > 1 ? "a coordinate reaches" : "across", "within 1e+30 of the origin",
                                "at least 1e-30 across", "scale the mesh"});
  }
  for (const double scale : {1e29, 1e-29}) {
    MeshData m = unit_tet();
    for (double& x : m.xyz) x *= scale;
    ReadReport report;
    const MeshData read = read_mesh(save(m), &report);
    EXPECT_EQ(report.inferred_model_faces, 4u) << scale;
  }
}

TEST_F(IoBadContent, CellOnAMissingVertex) {
  // Node 5 of nodes 1..4 crashes gmsh 4.8's msh 2.2 reader: checked before gmsh sees it.
  expect_read_error(save_text(std::string(kTetNodes) + "$Elements\n1\n1 4 2 0 1 1 2 3 5\n$EndElements\n"),
                    {"element 1 names node 5, which the file does not define"});
  expect_read_error(save_text(std::string(kTetNodes) + "$Elements\n1\n7 4 2 0 1 1 2 3 90\n$EndElements\n"),
                    {"element 7 names node 90"});
}

TEST_F(IoBadContent, DuplicateCells) {
  MeshData m = raw_mesh(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1}, {0, 1, 2, 3, 1, 2, 3, 4, 3, 1, 0, 2});
  expect_read_error(save(m), {"cells 0 and 2 are duplicates"});
}

TEST_F(IoBadContent, DuplicateCellsNamedByTheLeastVertexSetAndItsTwoFirstCells) {
  // Cells 0, 3, 4 on vertices {1 2 3 4}; cells 1 and 5 on {0 1 2 3}, the lesser set: its
  // pair is named, though 0 and 3 come first in the file.
  MeshData m = raw_mesh(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1},
                        {1, 2, 3, 4, 0, 1, 2, 3, 0, 0, 0, 0, 2, 1, 3, 4, 3, 1, 2, 4, 3, 1, 0, 2});
  m.cells[8] = 1, m.cells[9] = 2, m.cells[10] = 4, m.cells[11] = 0;  // cell 2: {0 1 2 4}, once
  expect_read_error(save(m), {"cells 1 and 5 are duplicates"});
}

TEST_F(IoBadContent, FacetOnThreeCells) {
  // Three tets on the triangle (0 1 2): apexes above, below and above again.
  MeshData m = raw_mesh(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0.2, 0.2, 2},
                        {0, 1, 2, 3, 0, 2, 1, 4, 0, 1, 2, 5});
  expect_read_error(save(m), {"facet (0 1 2) is on 3 cells (0, 1, 2)"});
}

TEST_F(IoBadContent, FlatTet) {
  MeshData m = raw_mesh(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0}, {0, 1, 2, 3, 0, 1, 4, 2});
  expect_read_error(save(m), {"cell 1 (vertices 0 1 4 2) is flat (zero volume)"});
}

TEST_F(IoBadContent, FlatTriangle) {
  // (1,0) (0,1) (-1,2) are collinear.
  MeshData m = raw_mesh(2, {0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 2, 0}, {0, 1, 2, 2, 1, 3});
  expect_read_error(save(m), {"cell 1 (vertices 2 1 3) is flat (zero area)"});
}

TEST_F(IoBadContent, HexahedraAreUnsupported) {
  const std::string hex =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n8\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
      "5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n$EndNodes\n$Elements\n1\n1 5 2 0 1 1 2 3 4 5 6 7 8\n$EndElements\n";
  expect_read_error(save_text(hex), {"unsupported element type: 5 (Hexahedron 8)"});
}

TEST_F(IoBadContent, QuadraticTetsAreUnsupported) {
  std::string text = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n10\n";
  const double p[10][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {.5, 0, 0}, {.5, .5, 0}, {0, .5, 0}, {0, 0, .5}, {0, .5, .5}, {.5, 0, .5}};
  for (int i = 0; i < 10; ++i)
    text += std::to_string(i + 1) + " " + std::to_string(p[i][0]) + " " + std::to_string(p[i][1]) + " " + std::to_string(p[i][2]) + "\n";
  text += "$EndNodes\n$Elements\n1\n1 11 2 0 1 1 2 3 4 5 6 7 8 9 10\n$EndElements\n";
  expect_read_error(save_text(text), {"unsupported element type: 11 (Tetrahedron 10)"});
}

TEST_F(IoBadContent, QuadsIn2DAreUnsupported) {
  const std::string quad = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
                           "$EndNodes\n$Elements\n1\n1 3 2 0 1 1 2 3 4\n$EndElements\n";
  expect_read_error(save_text(quad), {"unsupported element type: 3 (Quadrilateral 4)"});
}

TEST_F(IoBadContent, TrianglesOffThePlane) {
  MeshData m = raw_mesh(2, {0, 0, 0, 1, 0, 0.5, 0, 1, 0}, {0, 1, 2});
  expect_read_error(save(m), {"2D meshes must lie in the plane z = 0", "vertex 1 has z = 0.5"});
}

TEST_F(IoBadContent, FacetThatIsNotAFaceOfACell) {
  MeshData m = unit_tet({1, 1, 1});
  infer_boundary_classification(m);  // the tet's 4 faces, classified
  m.facets.insert(m.facets.end(), {1, 2, 4});
  m.facet_class.push_back(m.facet_class.back());
  expect_read_error(save(m), {"facet 4 (1 2 4) is not a face of any cell"});
}

TEST_F(IoBadContent, FacetsListedForPartOfTheBoundary) {
  MeshData m = unit_tet();
  m.facets = {1, 2, 3};
  m.facet_class = {{2, 1}};
  expect_read_error(save(m), {"boundary facet", "is not listed"});
}

// ---- orientation: repaired, and reported ----

MeshData flipped(MeshData m, std::size_t first, std::size_t last) {
  const auto per = static_cast<std::size_t>(m.dim + 1);
  for (std::size_t c = first; c < last; ++c) std::swap(m.cells[per * c], m.cells[per * c + 1]);
  return m;
}

TEST_F(IoBadContent, AllTetsInvertedAreReorientedAndReported) {
  const MeshData cube = test::kuhn_cube();
  ReadReport report;
  const MeshData m = read_mesh(save(flipped(cube, 0, 6)), &report);
  EXPECT_EQ(report.reoriented_cells, 6u);
  EXPECT_TRUE(report.all_reoriented);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_GT(test::signed_measure(m, c), 0) << "cell " << c;
    std::vector<std::uint32_t> got(&m.cells[4 * c], &m.cells[4 * c] + 4), want(&cube.cells[4 * c], &cube.cells[4 * c] + 4);
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    EXPECT_EQ(got, want) << "cell " << c << " must keep its vertices";
  }
}

TEST_F(IoBadContent, OneInvertedTetIsReorientedAndCounted) {
  ReadReport report;
  const MeshData m = read_mesh(save(flipped(test::kuhn_cube(), 2, 3)), &report);
  EXPECT_EQ(report.reoriented_cells, 1u);
  EXPECT_FALSE(report.all_reoriented);
  for (std::size_t c = 0; c < 6; ++c) EXPECT_GT(test::signed_measure(m, c), 0);
}

TEST_F(IoBadContent, ClockwiseTrianglesAreReoriented) {
  MeshData square = test::classified_square();
  ReadReport report;
  const MeshData m = read_mesh(save(flipped(square, 0, 2)), &report);
  EXPECT_EQ(report.reoriented_cells, 2u);
  EXPECT_TRUE(report.all_reoriented);
  for (std::size_t c = 0; c < 2; ++c) EXPECT_GT(test::signed_measure(m, c), 0);
}

}  // namespace
}  // namespace meshswap::io
