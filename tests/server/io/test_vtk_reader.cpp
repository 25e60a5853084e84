// The legacy VTK reader (io/vtk_reader.hpp), judged against what does not depend on it:
//  - gmsh's reading of version < 5 files (the path .vtk took before: gmsh 4.8 reads those),
//  - meshes the tests build, written in the 5.1 layout by a test-side writer (vtk51_writer.hpp)
//    and in the older layout by our own writer,
//  - region tags and interface facets counted here from the cells.
#include <cstdint>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "io/gmsh_model.hpp"
#include "io/gmsh_session.hpp"
#include "io/mesh_io.hpp"
#include "io/validate_steps.hpp"
#include "io_test_support.hpp"
#include "vtk51_writer.hpp"

namespace meshswap::io {
namespace {

using test::expect_read_error;
using test::expect_same_mesh;
using test::Vtk51Content;
using test::Vtk51Layout;
using test::VtkCellArray;

/// The region array names, most preferred first, as vtk_reader.hpp states the rule.
const std::vector<std::string> kRegionNames = {"CellEntityIds", "gmsh:geometrical", "gmsh:physical", "medit:ref"};

/// The 5.1 layouts a file is written in: ASCII and BINARY, 64- and 32-bit indices, each with
/// VTK 9's METADATA blocks.
std::vector<std::pair<std::string, Vtk51Layout>> layouts_51() {
  return {{"ascii64", {false, "vtktypeint64", true}},
          {"ascii32", {false, "vtktypeint32", true}},
          {"binary64", {true, "vtktypeint64", true}},
          {"binary32", {true, "vtktypeint32", true}}};
}

/// `file` as the old path read it: gmsh, then the same conversion and checks.
MeshData read_with_gmsh(const std::filesystem::path& file, ReadReport* report = nullptr) {
  const GmshSession session;
  return detail::checked_mesh_data(detail::to_mesh_data(detail::load_with_gmsh(file), detail::FileFormat::Vtk, file),
                                   file, report);
}

/// read_mesh must give what gmsh gave, field for field, and report the same repairs.
void expect_read_as_gmsh_reads(const std::filesystem::path& file) {
  ReadReport ours, gmsh;
  const MeshData mesh = read_mesh(file, &ours);
  const MeshData reference = read_with_gmsh(file, &gmsh);
  expect_same_mesh(reference, mesh);
  EXPECT_EQ(ours.reoriented_cells, gmsh.reoriented_cells);
  EXPECT_EQ(ours.all_reoriented, gmsh.all_reoriented);
  EXPECT_EQ(ours.classification_inferred, gmsh.classification_inferred);
  EXPECT_EQ(ours.inferred_model_faces, gmsh.inferred_model_faces);
}

/// kuhn_box(nx, ny, nz) with its classification inferred, so that write_mesh takes it.
MeshData classified_box(int nx, int ny, int nz) {
  MeshData m = test::kuhn_box(nx, ny, nz);
  infer_boundary_classification(m);
  return m;
}

/// kuhn_box(2, 2, 2) whose first 24 cells (the cubes with z in [0, 1]) are on region
/// (3, first) and the other 24 on (3, second), first < second; no facets.
MeshData two_region_box(int first = 1, int second = 2) {
  MeshData m = test::kuhn_box(2, 2, 2);
  for (std::size_t c = 0; c < m.cell_count(); ++c) m.cell_class[c] = {3, c < m.cell_count() / 2 ? first : second};
  m.model = {{{3, first}, "", {}}, {{3, second}, "", {}}};
  return m;
}

/// `m` as read_mesh must return it: its regions kept, the rest inferred from the cells.
MeshData as_read(MeshData m) {
  infer_boundary_classification(m);
  return m;
}

using Facet = std::vector<std::uint32_t>;  ///< vertex indices, sorted

/// The facets of `m` on two cells of different regions, found from the cells alone.
std::set<Facet> interface_facets(const MeshData& m) {
  const auto per = static_cast<std::size_t>(m.dim + 1);
  std::map<Facet, std::vector<std::size_t>> cells_of;
  for (std::size_t c = 0; c < m.cell_count(); ++c) {
    for (std::size_t left_out = 0; left_out < per; ++left_out) {
      Facet f;
      for (std::size_t k = 0; k < per; ++k)
        if (k != left_out) f.push_back(m.cells[c * per + k]);
      std::sort(f.begin(), f.end());
      cells_of[f].push_back(c);
    }
  }
  std::set<Facet> out;
  for (const auto& [f, cells] : cells_of)
    if (cells.size() == 2 && m.cell_class[cells[0]] != m.cell_class[cells[1]]) out.insert(f);
  return out;
}

/// The facets `m` lists, each with its class.
std::map<Facet, ModelRef> listed_facets(const MeshData& m) {
  const auto per = static_cast<std::size_t>(m.dim);
  std::map<Facet, ModelRef> out;
  for (std::size_t f = 0; f < m.facet_count(); ++f) {
    Facet v(m.facets.begin() + static_cast<std::ptrdiff_t>(f * per), m.facets.begin() + static_cast<std::ptrdiff_t>((f + 1) * per));
    std::sort(v.begin(), v.end());
    out[v] = m.facet_class[f];
  }
  return out;
}

class IoVtkReader : public ::testing::Test {
 protected:
  std::filesystem::path save(const std::string& name, const std::string& bytes) {
    test::write_text(dir / name, bytes);
    return dir / name;
  }

  std::filesystem::path save_51(const std::string& name, const Vtk51Content& v, const Vtk51Layout& layout = {}) {
    return save(name, test::vtk51_text(v, layout));
  }

  test::ScratchDir dir;
};

// ---- version < 5: the same as gmsh -----------------------------------------------------------

TEST_F(IoVtkReader, OurWritersBoxReadsAsGmshReadsIt) {
  write_mesh(classified_box(3, 2, 2), dir / "box.vtk");
  expect_read_as_gmsh_reads(dir / "box.vtk");
}

TEST_F(IoVtkReader, OurWritersSquareReadsAsGmshReadsIt) {
  write_mesh(test::classified_square(), dir / "square.vtk");
  expect_read_as_gmsh_reads(dir / "square.vtk");
}

TEST_F(IoVtkReader, Rand1ReadsAsGmshReadsIt) {
  // GRUMMP's file: POINTS float, printed with 8 decimals; no CELL_DATA.
  const char* data = std::getenv("MESHSWAP_SHARED_DATA");
  const auto rand1 = data ? std::filesystem::path(data) / "rand1.vtk" : std::filesystem::path();
  if (rand1.empty() || !std::filesystem::exists(rand1))
    GTEST_SKIP() << "rand1.vtk not found beside the project (../shared/data; MESHSWAP_SHARED_DATA names it)";
  expect_read_as_gmsh_reads(rand1);
}

// ---- version 5.1: the same as the older layout -----------------------------------------------

/// `m` (which write_mesh takes) in every 5.1 layout, with its regions as a FIELD array and
/// METADATA blocks, must read as our writer's older-layout file of it does, and that file
/// as gmsh reads it.
void expect_51_reads_as_legacy(const MeshData& m, const test::ScratchDir& dir) {
  write_mesh(m, dir / "legacy.vtk");
  ASSERT_TRUE(test::read_text(dir / "legacy.vtk").starts_with("# vtk DataFile Version 2.0\n"));
  ReadReport legacy_report;
  const MeshData legacy = read_mesh(dir / "legacy.vtk", &legacy_report);
  expect_same_mesh(read_with_gmsh(dir / "legacy.vtk"), legacy);
  EXPECT_EQ(legacy_report.regions_from, "CellEntityIds");  // our writer writes them as SCALARS
  Vtk51Content v = test::vtk51_of(m);
  v.cell_data.push_back(test::region_array("CellEntityIds", m));
  for (const auto& [name, layout] : layouts_51()) {
    SCOPED_TRACE(name);
    const auto file = dir / (name + ".vtk");
    test::write_text(file, test::vtk51_text(v, layout));
    ASSERT_TRUE(test::read_text(file).starts_with("# vtk DataFile Version 5.1\n"));
    ReadReport report;
    expect_same_mesh(legacy, read_mesh(file, &report));
    EXPECT_EQ(report.regions_from, "CellEntityIds");
    EXPECT_EQ(report.regions_ignored, "");
    EXPECT_EQ(report.reoriented_cells, legacy_report.reoriented_cells);
  }
}

TEST_F(IoVtkReader, Version51BoxReadsAsTheOlderLayout) { expect_51_reads_as_legacy(classified_box(2, 2, 1), dir); }

TEST_F(IoVtkReader, Version51SquareReadsAsTheOlderLayout) { expect_51_reads_as_legacy(test::classified_square(), dir); }

TEST_F(IoVtkReader, Version51MetadataIsSkippedWhereVtk9WritesIt) {
  // The same file with and without METADATA after POINTS and after the FIELD array (where
  // VTK 9 writes "METADATA / INFORMATION 0 / empty line"): one mesh, one region source.
  const MeshData box = test::kuhn_box(2, 1, 1);
  Vtk51Content v = test::vtk51_of(box);
  v.cell_data.push_back(test::region_array("CellEntityIds", box));
  for (const bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "binary" : "ascii");
    const std::string with = test::vtk51_text(v, {binary, "vtktypeint64", true});
    const std::string without = test::vtk51_text(v, {binary, "vtktypeint64", false});
    ASSERT_NE(with.find("METADATA\nINFORMATION 0\n\nCELLS "), std::string::npos) << "after POINTS";
    ASSERT_TRUE(with.ends_with("\nMETADATA\nINFORMATION 0\n\n")) << "after the FIELD array";
    ReadReport r_with, r_without;
    const MeshData a = read_mesh(save("with.vtk", with), &r_with);
    const MeshData b = read_mesh(save("without.vtk", without), &r_without);
    expect_same_mesh(as_read(box), a);
    expect_same_mesh(a, b);
    EXPECT_EQ(r_with.regions_from, "CellEntityIds");
    EXPECT_EQ(r_without.regions_from, "CellEntityIds");
  }
}

TEST_F(IoVtkReader, Version51WithoutCellDataIsOneRegion) {
  const MeshData box = test::kuhn_box(2, 1, 1);
  for (const auto& [name, layout] : layouts_51()) {
    SCOPED_TRACE(name);
    ReadReport report;
    expect_same_mesh(as_read(box), read_mesh(save_51(name + ".vtk", test::vtk51_of(box), layout), &report));
    EXPECT_EQ(report.regions_from, "");
    EXPECT_EQ(report.regions_ignored, "");
  }
}

TEST_F(IoVtkReader, Version51LowerCellsOfA3DMeshAreDropped) {
  // A vertex, a line and a triangle after the tets (a mesh exported with its lower elements,
  // tagged 7, 8, 9): the tets alone are the mesh, their regions the array's tet entries.
  const MeshData two = two_region_box();
  Vtk51Content v = test::vtk51_of(two);
  const std::vector<std::pair<int, std::vector<std::int64_t>>> lower = {{1, {0}}, {3, {0, 1}}, {5, {0, 1, 4}}};
  for (const auto& [type, points] : lower) {
    v.connectivity.insert(v.connectivity.end(), points.begin(), points.end());
    v.offsets.push_back(static_cast<std::int64_t>(v.connectivity.size()));
    v.types.push_back(type);
  }
  VtkCellArray tags = test::region_array("CellEntityIds", two);
  tags.values.insert(tags.values.end(), {7, 8, 9});
  v.cell_data.push_back(tags);
  for (const auto& [name, layout] : layouts_51()) {
    SCOPED_TRACE(name);
    ReadReport report;
    expect_same_mesh(as_read(two), read_mesh(save_51(name + ".vtk", v, layout), &report));
    EXPECT_EQ(report.regions_from, "CellEntityIds");
  }
}

// ---- regions from CELL_DATA ------------------------------------------------------------------

TEST_F(IoVtkReader, TwoRegionsComeBackFromOurWriter) {
  const MeshData two = two_region_box();
  const MeshData written = as_read(two);
  write_mesh(written, dir / "two.vtk");
  ReadReport report;
  const MeshData read = read_mesh(dir / "two.vtk", &report);
  EXPECT_EQ(read.cell_class, two.cell_class);
  EXPECT_EQ(report.regions_from, "CellEntityIds");
  EXPECT_EQ(report.regions_ignored, "");
  expect_same_mesh(written, read);

  // The interface, counted from the cells: the plane z = 1 of the 2 x 2 box, 4 unit squares
  // of 2 triangles each. Every one of them is listed, on one model face of its own.
  const std::set<Facet> interfaces = interface_facets(two);
  EXPECT_EQ(interfaces.size(), 8u);
  const auto listed = listed_facets(read);
  std::set<ModelRef> interface_faces;
  for (const Facet& f : interfaces) {
    const auto it = listed.find(f);
    ASSERT_NE(it, listed.end()) << "an interface facet is not listed";
    interface_faces.insert(it->second);
  }
  ASSERT_EQ(interface_faces.size(), 1u);
  for (const auto& [f, face] : listed) {
    if (!interfaces.contains(f)) {
      EXPECT_NE(face, *interface_faces.begin()) << "a boundary facet on the interface's face";
    }
  }
}

TEST_F(IoVtkReader, GmshPhysicalAsMeshioWritesIt) {
  // meshio writes gmsh's tags as FIELD FieldData arrays of one int component per cell.
  const MeshData tagged = two_region_box(5, 7);
  Vtk51Content v = test::vtk51_of(tagged);
  v.cell_data.push_back(test::region_array("gmsh:physical", tagged));
  for (const auto& [name, layout] : layouts_51()) {
    SCOPED_TRACE(name);
    ReadReport report;
    const MeshData read = read_mesh(save_51(name + ".vtk", v, layout), &report);
    EXPECT_EQ(read.cell_class, tagged.cell_class);
    expect_same_mesh(as_read(tagged), read);
    EXPECT_EQ(report.regions_from, "gmsh:physical");
    EXPECT_EQ(report.regions_ignored, "");
  }
}

TEST_F(IoVtkReader, EveryRegionNameIsRead) {
  const MeshData tagged = two_region_box(3, 4);
  for (const auto& region_name : kRegionNames) {
    for (const bool as_field : {true, false}) {
      SCOPED_TRACE(region_name + (as_field ? " in FIELD" : " as SCALARS"));
      Vtk51Content v = test::vtk51_of(tagged);
      v.cell_data.push_back(test::region_array(region_name, tagged));
      v.cell_data.back().as_field = as_field;
      ReadReport report;
      EXPECT_EQ(read_mesh(save_51("named.vtk", v), &report).cell_class, tagged.cell_class);
      EXPECT_EQ(report.regions_from, region_name);
    }
  }
}

TEST_F(IoVtkReader, ThePreferredNameWinsWhateverTheOrderInTheFile) {
  // Each pair of names: the less preferred one first in the file (SCALARS come before the
  // FIELD), with other tags; the preferred one's tags are the regions.
  const MeshData preferred = two_region_box(1, 2), other = two_region_box(8, 9);
  for (std::size_t a = 0; a < kRegionNames.size(); ++a) {
    for (std::size_t b = a + 1; b < kRegionNames.size(); ++b) {
      SCOPED_TRACE(kRegionNames[a] + " over " + kRegionNames[b]);
      Vtk51Content v = test::vtk51_of(preferred);
      v.cell_data.push_back(test::region_array(kRegionNames[b], other));
      v.cell_data.back().as_field = false;
      v.cell_data.push_back(test::region_array(kRegionNames[a], preferred));
      ReadReport report;
      EXPECT_EQ(read_mesh(save_51("both.vtk", v), &report).cell_class, preferred.cell_class);
      EXPECT_EQ(report.regions_from, kRegionNames[a]);
      EXPECT_EQ(report.regions_ignored, "");
    }
  }
}

/// A CellEntityIds array of the two-region box that cannot be region tags, and why.
struct UnusableArray {
  std::string what;
  VtkCellArray array;
  std::int64_t cell_data_count;  ///< -1: the cell count
  std::string reason;            ///< words the reason holds
};

std::vector<UnusableArray> unusable_arrays() {
  const VtkCellArray good = test::region_array("CellEntityIds", two_region_box());
  auto with = [&](std::size_t cell, double value, const std::string& type) {
    VtkCellArray a = good;
    a.values[cell] = value;
    a.type = type;
    return a;
  };
  VtkCellArray short_field = good;
  short_field.values.pop_back();
  VtkCellArray long_scalars = good;
  long_scalars.values.push_back(1);
  long_scalars.as_field = false;
  return {{"a zero", with(3, 0, "int"), -1, "cell 3 has 0"},
          {"a fraction", with(5, 2.5, "double"), -1, "cell 5 has 2.5"},
          {"a negative tag", with(2, -3, "int"), -1, "cell 2 has -3"},
          {"a tag beyond 2^31 - 1", with(4, 2147483648.0, "vtktypeint64"), -1, "cell 4 has 2147483648"},
          {"a FIELD array one short", short_field, -1, "47 values for 48 cells"},
          {"SCALARS under a CELL_DATA of one too many", long_scalars, 49, "49 values for 48 cells"}};
}

TEST_F(IoVtkReader, AnArrayThatCannotBeRegionTagsIsNotUsed) {
  const MeshData one_region = as_read(test::kuhn_box(2, 2, 2));
  for (const auto& [what, array, count, reason] : unusable_arrays()) {
    for (const bool binary : {false, true}) {
      SCOPED_TRACE(what + (binary ? ", binary" : ", ascii"));
      Vtk51Content v = test::vtk51_of(one_region);
      v.cell_data = {array};
      v.cell_data_count = count;
      ReadReport report;
      expect_same_mesh(one_region, read_mesh(save_51("unusable.vtk", v, {binary, "vtktypeint64", false}), &report));
      EXPECT_EQ(report.regions_from, "");
      EXPECT_NE(report.regions_ignored.find("CellEntityIds"), std::string::npos) << report.regions_ignored;
      EXPECT_NE(report.regions_ignored.find(reason), std::string::npos) << report.regions_ignored;
    }
  }
}

TEST_F(IoVtkReader, AnUnusableArrayGivesWayToTheNextName) {
  const MeshData two = two_region_box();
  Vtk51Content v = test::vtk51_of(two);
  v.cell_data.push_back(test::region_array("CellEntityIds", two));
  v.cell_data.back().values[0] = 0;
  v.cell_data.push_back(test::region_array("gmsh:physical", two));
  ReadReport report;
  expect_same_mesh(as_read(two), read_mesh(save_51("fallback.vtk", v), &report));
  EXPECT_EQ(report.regions_from, "gmsh:physical");
  EXPECT_NE(report.regions_ignored.find("CellEntityIds"), std::string::npos) << report.regions_ignored;
  EXPECT_NE(report.regions_ignored.find("cell 0 has 0"), std::string::npos) << report.regions_ignored;
}

// ---- bad 5.1 files ---------------------------------------------------------------------------

/// The unit cube's 6 tets (8 points, 7 offsets, 24 point indices), to be damaged.
Vtk51Content cube_51() { return test::vtk51_of(test::kuhn_cube()); }

/// `text` with its first `from` replaced by `to` (fails the test if there is none).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class IoVtkReaderBad51 : public IoVtkReader {
 protected:
  /// The cube changed by `edit`, in each layout: read_mesh must fail naming every word.
  template <class Edit>
  void expect_error(Edit edit, const std::vector<std::string>& words) {
    for (const auto& [name, layout] : layouts_51()) {
      SCOPED_TRACE(name);
      Vtk51Content v = cube_51();
      edit(v);
      expect_read_error(save_51("bad.vtk", v, layout), words);
    }
  }
};

TEST_F(IoVtkReaderBad51, TheUndamagedCubeIsGood) {
  for (const auto& [name, layout] : layouts_51())
    EXPECT_EQ(read_mesh(save_51("good.vtk", cube_51(), layout)).cell_count(), 6u) << name;
}

TEST_F(IoVtkReaderBad51, OffsetsNotStartingAtZero) {
  expect_error([](Vtk51Content& v) { v.offsets[0] = 1; }, {"OFFSETS of CELLS starts at 1, not 0"});
}

TEST_F(IoVtkReaderBad51, DecreasingOffsets) {
  expect_error([](Vtk51Content& v) { v.offsets[2] = 3; }, {"cell 1 has -1 points"});
  expect_error([](Vtk51Content& v) { v.offsets[2] = v.offsets[1]; }, {"cell 1 has 0 points"});
}

TEST_F(IoVtkReaderBad51, LastOffsetDifferentFromTheCellsSize) {
  expect_error([](Vtk51Content& v) { v.connectivity.push_back(0); },
               {"CELLS declares 25 point indices but its offsets end at 24"});
  expect_error([](Vtk51Content& v) { v.offsets.back() = 23; },
               {"CELLS declares 24 point indices but its offsets end at 23"});
  expect_error([](Vtk51Content& v) { v.offsets.back() = 25; },
               {"OFFSETS of CELLS reaches 25, beyond the 24 point indices"});
}

TEST_F(IoVtkReaderBad51, MissingArrayKeywords) {
  for (const auto& [name, layout] : layouts_51()) {
    SCOPED_TRACE(name);
    const std::string good = test::vtk51_text(cube_51(), layout);
    expect_read_error(save("no-offsets.vtk", replaced(good, "OFFSETS " + layout.index_type + "\n", "")),
                      {"CELLS of a version 5 file must be followed by OFFSETS"});
    // In ASCII the point indices read on as more offsets; in binary the keyword is missed.
    expect_read_error(save("no-connectivity.vtk", replaced(good, "CONNECTIVITY " + layout.index_type + "\n", "")),
                      {layout.binary ? "must be followed by CONNECTIVITY" : "OFFSETS section holds more than the 7 offsets"});
    expect_read_error(save("bad-type.vtk", replaced(good, "OFFSETS " + layout.index_type, "OFFSETS vtktypeint12")),
                      {"OFFSETS of unknown type 'vtktypeint12'"});
  }
}

TEST_F(IoVtkReaderBad51, PointIndexOutOfRange) {
  expect_error([](Vtk51Content& v) { v.connectivity[5] = 8; }, {"cell 1 names point 8, but there are 8 points"});
  expect_error([](Vtk51Content& v) { v.connectivity[9] = -1; }, {"cell 2 names point -1"});
}

TEST_F(IoVtkReaderBad51, ACellOf21Points) {
  expect_error(
      [](Vtk51Content& v) {
        for (int k = 0; k < 21; ++k) v.connectivity.push_back(k % 8);
        v.offsets.push_back(static_cast<std::int64_t>(v.connectivity.size()));
        v.types.push_back(7);  // a polygon: any number of points
      },
      {"cell 6 has 21 points (1 to 20"});
}

TEST_F(IoVtkReaderBad51, CellTypesCountDifferentFromTheCells) {
  expect_error([](Vtk51Content& v) { v.types.pop_back(); }, {"CELL_TYPES lists 5 types for 6 cells"});
  expect_error([](Vtk51Content& v) { v.types.push_back(10); }, {"CELL_TYPES lists 7 types for 6 cells"});
}

// A negative offset is refused before it is subtracted: the least int64 once overflowed the
// cell size's subtraction (a fuzzer's find, kept in tests/fuzz/regressions).
TEST_F(IoVtkReaderBad51, ANegativeOffset) {
  expect_error([](Vtk51Content& v) { v.offsets[2] = INT32_MIN; }, {"OFFSETS of CELLS holds a negative offset"});
  expect_error([](Vtk51Content& v) { v.offsets[3] = -4; }, {"OFFSETS of CELLS holds a negative offset, -4"});
}

// Two CELL_TYPES sections would give more types than cells (a fuzzer's find).
TEST_F(IoVtkReaderBad51, ASecondCellTypesSection) {
  for (const auto& [name, layout] : layouts_51()) {
    SCOPED_TRACE(name);
    const std::string good = test::vtk51_text(cube_51(), layout);
    const std::string types = good.substr(good.find("CELL_TYPES"));
    expect_read_error(save("two-types.vtk", good + types), {"a second CELL_TYPES section"});
  }
}

TEST_F(IoVtkReaderBad51, ATypeOfAnotherPointCount) {
  expect_error([](Vtk51Content& v) { v.types[2] = 5; }, {"cell 2 has 4 points but its VTK type 5 needs 3"});
}

TEST_F(IoVtkReaderBad51, UnsupportedCellTypes) {
  // The square's 4 corners as one quad; the cube's 8 as one hexahedron (VTK's corner order).
  Vtk51Content quad;
  const auto square = test::classified_square();
  quad.xyz.assign(square.xyz.begin(), square.xyz.end());
  quad.connectivity = {0, 1, 2, 3};
  quad.offsets = {0, 4};
  quad.types = {9};
  Vtk51Content hexahedron;
  const auto cube = test::kuhn_cube();
  hexahedron.xyz.assign(cube.xyz.begin(), cube.xyz.end());
  hexahedron.connectivity = {0, 1, 3, 2, 4, 5, 7, 6};
  hexahedron.offsets = {0, 8};
  hexahedron.types = {12};
  for (const auto& [name, layout] : layouts_51()) {
    SCOPED_TRACE(name);
    expect_read_error(save_51("quad.vtk", quad, layout), {"unsupported element type", "Quadrilateral"});
    expect_read_error(save_51("hexahedron.vtk", hexahedron, layout), {"unsupported element type", "Hexahedron"});
  }
  expect_error(
      [](Vtk51Content& v) {
        v.connectivity.insert(v.connectivity.end(), {0, 1, 3, 2});
        v.offsets.push_back(static_cast<std::int64_t>(v.connectivity.size()));
        v.types.push_back(9);
      },
      {"unsupported element type", "Quadrilateral", "cell 6"});
}

TEST_F(IoVtkReaderBad51, TruncatedBinaryArrays) {
  // Cut halfway through the array's bytes: the reader must see the file end before the
  // array does, whatever the index size.
  for (const auto& [name, layout] : layouts_51()) {
    if (!layout.binary) continue;
    SCOPED_TRACE(name);
    const std::string good = test::vtk51_text(cube_51(), layout);
    const auto bytes = static_cast<std::size_t>(layout.index_type == "vtktypeint64" ? 8 : 4);
    const auto offsets = good.find("OFFSETS " + layout.index_type + "\n") + 9 + layout.index_type.size();
    const auto connectivity = good.find("CONNECTIVITY " + layout.index_type + "\n") + 14 + layout.index_type.size();
    expect_read_error(save("offsets.vtk", good.substr(0, offsets + 3 * bytes + 1)),
                      {"truncated OFFSETS section: it declares 7 offsets"});
    expect_read_error(save("connectivity.vtk", good.substr(0, connectivity + 12 * bytes + 1)),
                      {"truncated CONNECTIVITY section: it declares 24 point indices"});
  }
}

}  // namespace
}  // namespace meshswap::io
