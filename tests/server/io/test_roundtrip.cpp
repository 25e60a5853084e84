// Round trips through our writers and gmsh's readers: read(write(m)) == m where the format
// can hold it; coordinates bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {

/// The Kuhn cube with coordinates that the shortest round-trip text must carry exactly: side
/// nextafter(1, 2), shifted by 1/3 in x, and (tiny, so the cube keeps its 6 flat sides) a
/// subnormal, -0, 1e-300 and 0.1 + 0.2 - 0.3.
MeshData awkward_cube() {
  MeshData m = test::kuhn_cube(std::nextafter(1.0, 2.0));
  for (std::size_t v = 0; v < 8; ++v) m.xyz[3 * v] += 1.0 / 3.0;
  m.xyz[3 * 0 + 1] = -0.0;
  m.xyz[3 * 0 + 2] = std::numeric_limits<double>::denorm_min();
  m.xyz[3 * 2 + 2] = 1e-300;
  m.xyz[3 * 1 + 1] = 0.1 + 0.2 - 0.3;
  return m;
}

MeshData classified_cube() {
  MeshData m = awkward_cube();
  infer_boundary_classification(m);
  // In the order read_mesh gives them: by (dim, tag).
  m.physicals.push_back({0, 300, "corner", {1}});
  m.physicals.push_back({2, 200, "", {1, 2}});
  m.physicals.push_back({2, 201, "top and side", {3, 4, 5}});
  m.physicals.push_back({3, 100, "solid", {1}});
  return m;
}

TEST(IoRoundTrip, MshSquareKeepsEverything) {
  test::ScratchDir dir;
  const MeshData square = test::classified_square();
  write_mesh(square, dir / "square.msh");
  ReadReport report;
  const MeshData back = read_mesh(dir / "square.msh", &report);
  test::expect_same_mesh(test::as_msh41_keeps_it(square), back);
  EXPECT_EQ(report.reoriented_cells, 0u);
  EXPECT_FALSE(report.classification_inferred);
}

TEST(IoRoundTrip, MshDropsOnlyThePointsAndLinesOfNoGroup) {
  // The square's four corner points are on no group, its walls and domain are: the points go
  // (as gmsh writes them), the walls' facets and the cells stay.
  test::ScratchDir dir;
  MeshData square = test::classified_square();
  ASSERT_EQ(square.lower.size(), 1u);
  ASSERT_EQ(square.lower[0].classes.size(), 4u);
  write_mesh(square, dir / "grouped.msh");
  const MeshData grouped = read_mesh(dir / "grouped.msh");
  EXPECT_TRUE(grouped.lower.empty());
  EXPECT_EQ(grouped.facets, square.facets);
  EXPECT_EQ(grouped.vertex_class, square.vertex_class) << "a vertex's entity is in its node block";
  square.physicals.clear();
  write_mesh(square, dir / "ungrouped.msh");
  EXPECT_EQ(read_mesh(dir / "ungrouped.msh").lower.size(), 1u) << "without groups every element is written";
}

TEST(IoRoundTrip, MshLeavesOutTheFacetsWeInferredWhereOnlyTheRegionsAreGrouped) {
  // gmsh's usual mesh: a group per volume and no facets in its file. The facets we inferred
  // for it are left out of our .msh 4.1 too (gmsh's rule, and meshio reads only such files)
  // and inferred again on reading, with the same tags. Facets a file gave are kept.
  test::ScratchDir dir;
  MeshData cube = awkward_cube();
  infer_boundary_classification(cube);
  cube.physicals.push_back({3, 100, "solid", {1}});
  write_mesh(cube, dir / "volumes.msh");
  ReadReport report;
  const MeshData back = read_mesh(dir / "volumes.msh", &report);
  EXPECT_TRUE(report.classification_inferred) << "the file lists no facets";
  EXPECT_EQ(back.facets, cube.facets);
  EXPECT_EQ(back.facet_class, cube.facet_class);
  EXPECT_EQ(back.vertex_class, cube.vertex_class);
  EXPECT_EQ(back.physicals.size(), 1u);

  for (auto& e : cube.model) e.inferred = false;  // as if a file had given them
  write_mesh(cube, dir / "given.msh");
  ReadReport given;
  const MeshData kept = read_mesh(dir / "given.msh", &given);
  EXPECT_FALSE(given.classification_inferred) << "the file lists its facets";
  EXPECT_EQ(kept.facets, cube.facets);
}

TEST(IoRoundTrip, MshCubeKeepsEverythingBitExact) {
  test::ScratchDir dir;
  const MeshData cube = classified_cube();
  write_mesh(cube, dir / "cube.msh");
  const MeshData back = read_mesh(dir / "cube.msh");
  test::expect_same_mesh(test::as_msh41_keeps_it(cube), back);
  EXPECT_TRUE(std::signbit(back.xyz[1])) << "-0 must stay -0";
  EXPECT_EQ(back.xyz[2], std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(back.xyz[3 * 7], 1.0 / 3.0 + std::nextafter(1.0, 2.0));
}

}  // namespace
}  // namespace meshswap::io

namespace meshswap::io {
namespace {

/// The classification gmsh gives a Medit file's vertices: the lowest-dimensional element
/// entity touching the vertex, the smallest tag among equals.
std::vector<ModelRef> lowest_element_entity(const MeshData& m) {
  std::vector<ModelRef> out(m.vertex_count(), ModelRef{99, 0});
  auto offer = [&](const std::vector<std::uint32_t>& vertices, const std::vector<ModelRef>& classes) {
    const std::size_t per = vertices.size() / classes.size();
    for (std::size_t i = 0; i < vertices.size(); ++i) out[vertices[i]] = std::min(out[vertices[i]], classes[i / per]);
  };
  offer(m.cells, m.cell_class);
  offer(m.facets, m.facet_class);
  for (const auto& l : m.lower)
    if (l.dim == 1) offer(l.vertices, l.classes);
  return out;
}

TEST(IoRoundTrip, VtkKeepsGeometryAndReinfersTheClassification) {
  test::ScratchDir dir;
  const MeshData cube = classified_cube();
  write_mesh(cube, dir / "cube.vtk");
  ReadReport report;
  const MeshData back = read_mesh(dir / "cube.vtk", &report);
  MeshData expected = awkward_cube();
  infer_boundary_classification(expected);
  test::expect_same_mesh(expected, back);
  EXPECT_TRUE(report.classification_inferred);
  EXPECT_EQ(report.inferred_model_faces, 6u);
  EXPECT_NE(test::read_text(dir / "cube.vtk").find("CellEntityIds"), std::string::npos);
}

TEST(IoRoundTrip, Msh41BinaryKeepsWhatTheTextKeepsBitExact) {
  // gmsh's binary 4.1 (file type 1): the same mesh back as from the text file, the awkward
  // coordinates bit for bit; the reading says the file was binary, so a swap writes it so.
  test::ScratchDir dir;
  for (const MeshData& m : {classified_cube(), test::classified_square()}) {
    const auto text = dir / "text.msh", binary = dir / "binary.msh";
    write_mesh(m, text);
    write_mesh(m, binary, OutputFormat::msh41_binary);
    EXPECT_TRUE(test::read_text(binary).starts_with("$MeshFormat\n4.1 1 8\n"));
    ReadReport text_report, binary_report;
    const MeshData from_text = read_mesh(text, &text_report);
    const MeshData from_binary = read_mesh(binary, &binary_report);
    EXPECT_FALSE(text_report.msh_binary);
    EXPECT_TRUE(binary_report.msh_binary);
    EXPECT_EQ(binary_report.msh_version, "4.1");
    test::expect_same_mesh(from_text, from_binary);
    test::expect_same_mesh(test::as_msh41_keeps_it(m), from_binary);
  }
}

TEST(IoRoundTrip, Msh22KeepsAllButTheEntitiesBoundariesAndNames) {
  // 2.2 has no $Entities: what an element names (its entity and one physical group) survives,
  // the entities' boundaries and names do not.
  test::ScratchDir dir;
  for (const MeshData& m : {classified_cube(), test::classified_square()}) {
    const auto file = dir / (m.dim == 3 ? "cube22.msh" : "square22.msh");
    write_mesh(m, file, OutputFormat::msh22);
    EXPECT_TRUE(test::read_text(file).starts_with("$MeshFormat\n2.2 0 8\n"));
    ReadReport report;
    const MeshData back = read_mesh(file, &report);
    EXPECT_EQ(report.msh_version, "2.2");
    MeshData expected = m;
    for (auto& e : expected.model) e.boundary_tags.clear(), e.name.clear();
    test::expect_same_mesh(expected, back);
  }
}

TEST(IoRoundTrip, AFormatThatDoesNotFitTheExtensionIsRefused) {
  test::ScratchDir dir;
  for (const auto& [name, format] : std::vector<std::pair<std::string, OutputFormat>>{
           {"a.vtk", OutputFormat::msh22}, {"a.msh", OutputFormat::vtk}, {"a.mesh", OutputFormat::msh41},
           {"a.vtu", OutputFormat::msh41_binary}}) {
    try {
      write_mesh(classified_cube(), dir / name, format);
      ADD_FAILURE() << name << " written as " << output_format_name(format);
    } catch (const MeshFileError& e) {
      EXPECT_NE(std::string(e.what()).find("does not fit the extension"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir / name));
  }
}

TEST(IoRoundTrip, MeditKeepsRefs3D) {
  test::ScratchDir dir;
  const MeshData cube = classified_cube();
  write_mesh(cube, dir / "cube.mesh");
  ReadReport report;
  const MeshData back = read_mesh(dir / "cube.mesh", &report);
  EXPECT_FALSE(report.classification_inferred);
  ASSERT_EQ(back.xyz.size(), cube.xyz.size());
  EXPECT_EQ(0, std::memcmp(back.xyz.data(), cube.xyz.data(), cube.xyz.size() * sizeof(double)));
  EXPECT_EQ(back.cells, cube.cells);
  EXPECT_EQ(back.cell_class, cube.cell_class);
  EXPECT_EQ(back.facets, cube.facets);
  EXPECT_EQ(back.facet_class, cube.facet_class);
  ASSERT_EQ(back.lower.size(), 1u);  // the lines; Medit has no point elements for gmsh
  EXPECT_EQ(back.lower[0].vertices, cube.lower[1].vertices);
  EXPECT_EQ(back.lower[0].classes, cube.lower[1].classes);
  EXPECT_EQ(back.vertex_class, lowest_element_entity(cube));
  EXPECT_TRUE(back.physicals.empty());
}

TEST(IoRoundTrip, MeditKeepsRefs2D) {
  test::ScratchDir dir;
  const MeshData square = test::classified_square();
  write_mesh(square, dir / "square.mesh");
  const MeshData back = read_mesh(dir / "square.mesh");
  EXPECT_EQ(back.dim, 2);
  EXPECT_EQ(back.xyz, square.xyz);
  EXPECT_EQ(back.cells, square.cells);
  EXPECT_EQ(back.cell_class, square.cell_class);
  EXPECT_EQ(back.facets, square.facets);
  EXPECT_EQ(back.facet_class, square.facet_class);
  EXPECT_EQ(back.vertex_class, lowest_element_entity(square));
}

TEST(IoRoundTrip, WritingReplacesAnExistingFileAndLeavesNoTemporary) {
  test::ScratchDir dir;
  test::write_text(dir / "out.msh", "old content");
  write_mesh(test::classified_square(), dir / "out.msh");
  EXPECT_EQ(test::list_dir(dir.path()), std::vector<std::string>{"out.msh"});
  EXPECT_TRUE(test::read_text(dir / "out.msh").starts_with("$MeshFormat\n4.1 0 8\n"));
}

}  // namespace
}  // namespace meshswap::io
