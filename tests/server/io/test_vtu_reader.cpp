// The .vtu reader (io/vtu_reader.hpp), judged against what does not depend on it:
//  - our writer's .vtu read back to the mesh written, and to what the legacy .vtk of the same
//    mesh reads to;
//  - small files written by hand (ascii, and base64 made offline) or by a test-side writer in
//    every encoding (vtu_test_writer.hpp), whose cells and regions are written here by hand;
//  - faults, each of which must be a MeshFileError naming the file and the reason.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "io_test_support.hpp"
#include "vtu_test_writer.hpp"

namespace meshswap::io {
namespace {

using test::VtuTestArray;
using test::VtuTestContent;
using test::VtuTestLayout;

// ---- the two-tet mesh, by hand ---------------------------------------------------------------
//   points 0 (0,0,0) 1 (1,0,0) 2 (0,1,0) 3 (0,0,1) 4 (1,1,1)
//   cells  (0 1 2 3) on region 3, (1 2 3 4) on region 7: both positively oriented

const std::vector<double> kTwoTetXyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
const std::vector<std::uint32_t> kTwoTetCells = {0, 1, 2, 3, 1, 2, 3, 4};
const std::vector<ModelRef> kTwoTetRegions = {{3, 3}, {3, 7}};

constexpr const char* kTwoTetAscii = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
  <UnstructuredGrid>
    <Piece NumberOfPoints="5" NumberOfCells="2">
      <Points>
        <DataArray type="Float64" Name="Points" NumberOfComponents="3" format="ascii">
          0 0 0  1 0 0  0 1 0  0 0 1  1 1 1
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3 1 2 3 4</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">4 8</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">10 10</DataArray>
      </Cells>
      <CellData Scalars="CellEntityIds">
        <DataArray type="Int32" Name="CellEntityIds" format="ascii">3 7</DataArray>
      </CellData>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)";

/// The same mesh in binary, UInt32 headers, each header encoded apart from its data (base64
/// made offline by Python's struct and base64 modules, as meshio encodes).
constexpr const char* kTwoTetBinary = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt32">
  <UnstructuredGrid>
    <Piece NumberOfPoints="5" NumberOfCells="2">
      <Points>
        <DataArray type="Float64" Name="Points" NumberOfComponents="3" format="binary">
eAAAAA==AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA8D8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAADwPwAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAPA/AAAAAAAA8D8AAAAAAADwPwAAAAAAAPA/
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="binary">
QAAAAA==AAAAAAAAAAABAAAAAAAAAAIAAAAAAAAAAwAAAAAAAAABAAAAAAAAAAIAAAAAAAAAAwAAAAAAAAAEAAAAAAAAAA==
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="binary">EAAAAA==BAAAAAAAAAAIAAAAAAAAAA==</DataArray>
        <DataArray type="UInt8" Name="types" format="binary">AgAAAA==Cgo=</DataArray>
      </Cells>
      <CellData>
        <DataArray type="Int32" Name="CellEntityIds" format="binary">CAAAAA==AwAAAAcAAAA=</DataArray>
      </CellData>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)";

/// The two-tet mesh for the test-side writer, its regions under `name` as `type`.
VtuTestContent two_tet_content(const std::string& name = "CellEntityIds", const std::string& type = "Int32") {
  VtuTestContent c;
  c.points.values = kTwoTetXyz;
  c.connectivity.values = {0, 1, 2, 3, 1, 2, 3, 4};
  c.offsets.values = {4, 8};
  c.types.values = {10, 10};
  c.cell_data.push_back({name, type, 1, {3, 7}});
  return c;
}

/// Every encoding the writer has, by name.
std::vector<std::pair<std::string, VtuTestLayout>> vtu_encodings() {
  auto layout = [](std::string format) {
    VtuTestLayout l;
    l.format = std::move(format);
    return l;
  };
  std::vector<std::pair<std::string, VtuTestLayout>> out;
  out.emplace_back("ascii", layout("ascii"));
  out.emplace_back("binary-uint32", layout("binary"));
  out.emplace_back("binary-uint64", layout("binary")), out.back().second.uint64_header = true;
  out.emplace_back("binary-one-base64-stream", layout("binary")), out.back().second.header_apart = false;
  out.emplace_back("binary-zlib", layout("binary")), out.back().second.zlib = true;
  // Blocks of 16 bytes: the points' 120 bytes in 8 blocks, the last of 8.
  out.emplace_back("binary-zlib-small-blocks", layout("binary")), out.back().second.zlib = true, out.back().second.block_size = 16;
  // Blocks of 8: every array a whole number of blocks; the last block's size 0 (VTK) or 8 (meshio).
  for (const bool zero : {true, false}) {
    out.emplace_back(zero ? "binary-zlib-uint64-whole-last-0" : "binary-zlib-uint64-whole-last-8", layout("binary"));
    VtuTestLayout& l = out.back().second;
    l.zlib = true, l.uint64_header = true, l.block_size = 8, l.last_block_zero_when_full = zero;
  }
  out.emplace_back("appended-raw", layout("appended"));
  out.emplace_back("appended-raw-zlib", layout("appended")), out.back().second.zlib = true;
  out.emplace_back("appended-raw-uint64", layout("appended")), out.back().second.uint64_header = true;
  out.emplace_back("appended-base64", layout("appended")), out.back().second.appended_base64 = true;
  out.emplace_back("appended-base64-zlib-uint64", layout("appended"));
  out.back().second.appended_base64 = true, out.back().second.zlib = true, out.back().second.uint64_header = true;
  out.emplace_back("big-endian-binary", layout("binary")), out.back().second.big_endian = true;
  out.emplace_back("big-endian-binary-zlib-uint64", layout("binary"));
  out.back().second.big_endian = true, out.back().second.zlib = true, out.back().second.uint64_header = true;
  out.emplace_back("big-endian-appended-raw", layout("appended")), out.back().second.big_endian = true;
  return out;
}

class IoVtuReader : public ::testing::Test {
 protected:
  std::filesystem::path save(const std::string& name, const std::string& bytes) {
    test::write_text(dir / name, bytes);
    return dir / name;
  }

  /// read_mesh(file) must give the two-tet mesh, its regions from `regions_from`.
  void expect_two_tets(const std::filesystem::path& file, const std::string& regions_from = "CellEntityIds") {
    ReadReport report;
    const MeshData m = read_mesh(file, &report);
    EXPECT_EQ(m.dim, 3);
    EXPECT_EQ(std::vector<double>(m.xyz.begin(), m.xyz.end()), kTwoTetXyz);
    EXPECT_EQ(m.cells, kTwoTetCells);
    EXPECT_EQ(m.cell_class, kTwoTetRegions);
    EXPECT_EQ(report.reoriented_cells, 0u);
    EXPECT_EQ(report.regions_from, regions_from);
    EXPECT_EQ(report.regions_ignored, "");
  }

  test::ScratchDir dir;
};

// ---- our writer's files ----------------------------------------------------------------------

/// kuhn_box(2, 2, 2) with coordinates no short decimal holds (x 0.1, then + 1/3), its lower
/// half on region 2 and its upper half on region 5, classified for the writer.
MeshData two_region_vtu_box() {
  MeshData m = test::kuhn_box(2, 2, 2);
  for (double& x : m.xyz) x = x * 0.1 + 1.0 / 3;
  for (std::size_t c = 0; c < m.cell_count(); ++c) m.cell_class[c] = {3, c < m.cell_count() / 2 ? 2 : 5};
  m.model = {{{3, 2}, "", {}}, {{3, 5}, "", {}}};
  m.vertex_class.assign(m.vertex_count(), {3, 2});
  infer_boundary_classification(m);
  return m;
}

/// A 3 x 2 grid of squares, two triangles each, coordinates x 0.7 + 0.01; the left column on
/// region 4, the rest on region 9, classified for the writer.
MeshData two_region_vtu_square() {
  MeshData m;
  m.dim = 2;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 3; ++i) m.xyz.insert(m.xyz.end(), {i * 0.7 + 0.01, j * 0.7 + 0.01, 0});
  for (std::uint32_t j = 0; j < 2; ++j)
    for (std::uint32_t i = 0; i < 3; ++i) {
      const std::uint32_t a = i + 4 * j, b = a + 1, c = a + 5, d = a + 4;
      m.cells.insert(m.cells.end(), {a, b, c, a, c, d});
      const int region = i == 0 ? 4 : 9;
      m.cell_class.insert(m.cell_class.end(), {{2, region}, {2, region}});
    }
  m.model = {{{2, 4}, "", {}}, {{2, 9}, "", {}}};
  m.vertex_class.assign(m.vertex_count(), {2, 4});
  infer_boundary_classification(m);
  return m;
}

TEST_F(IoVtuReader, OurWritersFilesReadBackToTheMeshWritten) {
  for (const MeshData& written : {two_region_vtu_box(), two_region_vtu_square()}) {
    SCOPED_TRACE(written.dim == 3 ? "3D" : "2D");
    write_mesh(written, dir / "mesh.vtu");
    write_mesh(written, dir / "mesh.vtk");
    ReadReport report;
    const MeshData read = read_mesh(dir / "mesh.vtu", &report);
    EXPECT_EQ(read.xyz, written.xyz);  // bit for bit
    EXPECT_EQ(read.cells, written.cells);
    EXPECT_EQ(read.cell_class, written.cell_class);
    EXPECT_EQ(report.regions_from, "CellEntityIds");
    EXPECT_EQ(report.regions, 2u);
    // The rest of the classification is inferred, as from the legacy file of the same mesh.
    test::expect_same_mesh(read_mesh(dir / "mesh.vtk"), read);
  }
}

// ---- hand-written files, every encoding ------------------------------------------------------

TEST_F(IoVtuReader, AsciiByHand) { expect_two_tets(save("ascii.vtu", kTwoTetAscii)); }

TEST_F(IoVtuReader, BinaryByHand) { expect_two_tets(save("binary.vtu", kTwoTetBinary)); }

TEST_F(IoVtuReader, EveryEncodingReadsTheSameCells) {
  for (const auto& [name, layout] : vtu_encodings()) {
    SCOPED_TRACE(name);
    const std::string text = test::vtu_test_text(two_tet_content(), layout);
    ASSERT_EQ(text.find("\"" + layout.format + "\"") != std::string::npos, true);
    expect_two_tets(save(name + ".vtu", text));
  }
}

TEST_F(IoVtuReader, EveryTypeOfRegionTagsAndFloat32Points) {
  for (const char* type : {"Int8", "Int16", "Int32", "Int64", "UInt8", "UInt16", "UInt32", "UInt64", "Float32", "Float64"}) {
    for (const auto& [name, layout] : vtu_encodings()) {
      SCOPED_TRACE(std::string(type) + " " + name);
      VtuTestContent c = two_tet_content("CellEntityIds", type);
      c.points.type = "Float32";  // 0 and 1: exact in a float
      if (!std::string(type).starts_with("Float")) c.connectivity.type = c.offsets.type = c.types.type = type;
      expect_two_tets(save("typed.vtu", test::vtu_test_text(c, layout)));
    }
  }
}

TEST_F(IoVtuReader, RawAppendedBytesMayHoldAnything) {
  // A skipped CellData array whose raw bytes are markup, NUL and a byte invalid in UTF-8,
  // and a coordinate whose bytes hold '<' and '&'.
  VtuTestContent c = two_tet_content();
  const std::string markup = std::string("</AppendedData></VTKFile>&<") + '\0' + "\xff";
  VtuTestArray note{"note", "UInt8", 1, {}};
  for (const char ch : markup) note.values.push_back(static_cast<unsigned char>(ch));
  c.cell_data.insert(c.cell_data.begin(), note);
  const double odd = std::bit_cast<double>(std::uint64_t{0x3FF03C263C26FF00});
  c.points.values[12] = odd;
  VtuTestLayout layout;
  layout.format = "appended";
  const std::string text = test::vtu_test_text(c, layout);
  ASSERT_NE(text.find(markup), std::string::npos);
  const MeshData m = read_mesh(save("raw.vtu", text));
  swap::LargeVector<double> xyz(kTwoTetXyz.begin(), kTwoTetXyz.end());
  xyz[12] = odd;
  EXPECT_EQ(m.xyz, xyz);
  EXPECT_EQ(m.cells, kTwoTetCells);
  EXPECT_EQ(m.cell_class, kTwoTetRegions);
}

// ---- the legacy reader's rules, in a .vtu ----------------------------------------------------

TEST_F(IoVtuReader, LowerCellsOfA3DMeshAreDropped) {
  // A vertex, a line and a triangle before the tets, tagged 1, 2, 8: the tets alone are the mesh.
  VtuTestContent c = two_tet_content();
  c.connectivity.values = {4, 0, 1, 0, 1, 2, 0, 1, 2, 3, 1, 2, 3, 4};
  c.offsets.values = {1, 3, 6, 10, 14};
  c.types.values = {1, 3, 5, 10, 10};
  c.cell_data[0].values = {1, 2, 8, 3, 7};
  for (const auto& [name, layout] : vtu_encodings()) {
    SCOPED_TRACE(name);
    expect_two_tets(save("lower.vtu", test::vtu_test_text(c, layout)));
  }
}

TEST_F(IoVtuReader, TrianglesAreA2DMeshTheirLinesDropped) {
  // The unit square as (0 1 2), (0 2 3) on regions 4 and 6, with a line on its boundary.
  VtuTestContent c;
  c.points.values = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  c.connectivity.values = {0, 1, 0, 1, 2, 0, 2, 3};
  c.offsets.values = {2, 5, 8};
  c.types.values = {3, 5, 5};
  c.cell_data.push_back({"gmsh:physical", "Int32", 1, {11, 4, 6}});
  ReadReport report;
  const MeshData m = read_mesh(save("square.vtu", test::vtu_test_text(c)), &report);
  EXPECT_EQ(m.dim, 2);
  EXPECT_EQ(m.cells, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(m.cell_class, (std::vector<ModelRef>{{2, 4}, {2, 6}}));
  EXPECT_EQ(report.regions_from, "gmsh:physical");
}

TEST_F(IoVtuReader, ThePreferredRegionNameWinsAndOthersAreSkipped) {
  // medit:ref first in the file, a 3-component CellEntityIds (skipped), then gmsh:geometrical.
  VtuTestContent c = two_tet_content("medit:ref");
  c.cell_data[0].values = {8, 9};
  c.cell_data.push_back({"CellEntityIds", "Int32", 3, {1, 1, 1, 2, 2, 2}});
  c.cell_data.push_back({"gmsh:geometrical", "Int32", 1, {3, 7}});
  for (const auto& [name, layout] : vtu_encodings()) {
    SCOPED_TRACE(name);
    expect_two_tets(save("names.vtu", test::vtu_test_text(c, layout)), "gmsh:geometrical");
  }
}

TEST_F(IoVtuReader, AnArrayThatCannotBeRegionTagsIsNotUsedAndSaysWhy) {
  const std::vector<std::pair<std::vector<double>, std::string>> bad = {
      {{3, 0}, "cell 1 has 0"}, {{2.5, 7}, "cell 0 has 2.5"}, {{3}, "1 values for 2 cells"}, {{3, 7, 9}, "3 values for 2 cells"}};
  for (const auto& [values, reason] : bad) {
    SCOPED_TRACE(reason);
    VtuTestContent c = two_tet_content("CellEntityIds", "Float64");
    c.cell_data[0].values = values;
    ReadReport report;
    const MeshData m = read_mesh(save("unusable.vtu", test::vtu_test_text(c)), &report);
    EXPECT_EQ(m.cell_class, (std::vector<ModelRef>{{3, 1}, {3, 1}}));
    EXPECT_EQ(report.regions_from, "");
    EXPECT_NE(report.regions_ignored.find("CellData CellEntityIds not used as regions"), std::string::npos) << report.regions_ignored;
    EXPECT_NE(report.regions_ignored.find(reason), std::string::npos) << report.regions_ignored;
  }
}

TEST_F(IoVtuReader, WithoutCellDataIsOneRegion) {
  VtuTestContent c = two_tet_content();
  c.cell_data.clear();
  ReadReport report;
  const MeshData m = read_mesh(save("plain.vtu", test::vtu_test_text(c)), &report);
  EXPECT_EQ(m.cells, kTwoTetCells);
  EXPECT_EQ(m.cell_class, (std::vector<ModelRef>{{3, 1}, {3, 1}}));
  EXPECT_EQ(report.regions_from, "");
}

// ---- bad files -------------------------------------------------------------------------------

/// `text` with its first `from` replaced by `to` (fails the test if there is none).
std::string vtu_replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The two-tet mesh in `layout`, its points array replaced by one of `points_text` (a
/// DataArray's base64, as it stands in the file).
std::string with_binary_points(const std::string& points_base64, const VtuTestLayout& layout) {
  const std::string text = test::vtu_test_text(two_tet_content(), layout);
  const auto open = text.find("format=\"binary\">", text.find("Name=\"Points\"")) + 16;
  const auto close = text.find("</DataArray>", open);
  return text.substr(0, open) + "\n" + points_base64 + "\n" + text.substr(close);
}

struct BadVtu {
  std::string what;
  std::string text;
  std::vector<std::string> words;
};

std::vector<BadVtu> bad_vtus() {
  const std::string ascii = kTwoTetAscii;
  VtuTestLayout binary;
  binary.format = "binary";
  VtuTestLayout zlib = binary;
  zlib.zlib = true;
  VtuTestLayout appended;
  appended.format = "appended";
  const std::string appended_text = test::vtu_test_text(two_tet_content(), appended);
  std::string header_of_terabytes;
  test::vtu_put(header_of_terabytes, std::uint64_t{1} << 40, 8, false);
  std::string header_of_4e9, zlib_garbage, zlib_blocks;
  test::vtu_put(header_of_4e9, 4000000000u, 4, false);
  for (const std::uint64_t v : {1, 120, 120, 10}) test::vtu_put(zlib_garbage, v, 4, false);
  for (const std::uint64_t v : {4000000000u, 8u, 8u}) test::vtu_put(zlib_blocks, v, 4, false);
  VtuTestLayout uint64 = binary;
  uint64.uint64_header = true;
  return {
      {"empty", "", {"not well-formed XML"}},
      {"cut in the middle", ascii.substr(0, ascii.size() / 2), {"not well-formed XML", "line"}},
      {"not VTK", "<?xml version=\"1.0\"?>\n<mesh/>\n", {"its root element is <mesh>, not <VTKFile>"}},
      {"a DOCTYPE", "<?xml version=\"1.0\"?>\n<!DOCTYPE VTKFile [<!ENTITY a \"b\">]>\n<VTKFile/>\n", {"DOCTYPE"}},
      {"PolyData", vtu_replaced(ascii, "type=\"UnstructuredGrid\"", "type=\"PolyData\""), {"of type 'PolyData'"}},
      {"no piece", "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid/></VTKFile>", {"no <Piece>"}},
      {"two pieces", vtu_replaced(ascii, "  </UnstructuredGrid>", ascii.substr(ascii.find("    <Piece"), ascii.find("  </UnstructuredGrid>") - ascii.find("    <Piece")) + "  </UnstructuredGrid>"),
       {"2 <Piece> elements"}},
      {"no Points", vtu_replaced(vtu_replaced(ascii, "<Points>", "<Pts>"), "</Points>", "</Pts>"), {"has no <Points>"}},
      {"no offsets", vtu_replaced(ascii, "Name=\"offsets\"", "Name=\"offset\""), {"has no DataArray named 'offsets'"}},
      {"no NumberOfPoints", vtu_replaced(ascii, "NumberOfPoints=\"5\"", ""), {"has no NumberOfPoints"}},
      {"points of 2 components", vtu_replaced(ascii, "NumberOfComponents=\"3\"", "NumberOfComponents=\"2\""), {"NumberOfComponents is '2'"}},
      {"more points declared", vtu_replaced(ascii, "NumberOfPoints=\"5\"", "NumberOfPoints=\"6\""),
       {"'Points' of <Points>", "holds only 15 of the 18 values NumberOfPoints x 3 calls for"}},
      {"fewer points declared", vtu_replaced(ascii, "NumberOfPoints=\"5\"", "NumberOfPoints=\"4\""), {"holds more than the 12 values"}},
      {"a tera of points", vtu_replaced(ascii, "NumberOfPoints=\"5\"", "NumberOfPoints=\"1000000000000\""), {"NumberOfPoints is 1000000000000, more than meshswap reads"}},
      {"more cells declared", vtu_replaced(ascii, "NumberOfCells=\"2\"", "NumberOfCells=\"3\""),
       {"'offsets' of <Cells>", "holds only 2 of the 3 values NumberOfCells calls for"}},
      {"offsets not increasing", vtu_replaced(ascii, ">4 8<", ">4 4<"), {"cell 1 ends at 4, not after its start 4"}},
      {"connectivity beyond the last offset", vtu_replaced(ascii, ">0 1 2 3 1 2 3 4<", ">0 1 2 3 1 2 3 4 0<"),
       {"'connectivity'", "holds more than the 8 values the last offset calls for"}},
      {"connectivity short of the last offset", vtu_replaced(ascii, ">0 1 2 3 1 2 3 4<", ">0 1 2 3 1 2 3<"),
       {"holds only 7 of the 8 values the last offset calls for"}},
      {"a point index out of range", vtu_replaced(ascii, ">0 1 2 3 1 2 3 4<", ">0 1 2 3 1 2 3 5<"), {"cell 1 names point 5, but there are 5 points"}},
      {"a negative point index", vtu_replaced(ascii, ">0 1 2 3 1 2 3 4<", ">0 1 2 -1 1 2 3 4<"), {"cell 0 names point -1"}},
      {"an infinite coordinate", vtu_replaced(ascii, "1 1 1", "1 inf 1"), {"non-finite coordinate"}},
      {"a coordinate beyond double", vtu_replaced(ascii, "1 1 1", "1 1e400 1"), {"non-finite coordinate"}},
      {"a word for a number", vtu_replaced(ascii, "1 1 1", "1 one 1"), {"value 13 is 'one', not a number"}},
      {"a quadrilateral", vtu_replaced(ascii, ">10 10<", ">10 9<"), {"unsupported element type", "Quadrilateral"}},
      {"an unknown cell type", vtu_replaced(ascii, ">10 10<", ">10 99<"), {"unsupported VTK cell type 99 (cell 1)"}},
      {"a cell of the wrong size", vtu_replaced(ascii, ">10 10<", ">10 5<"), {"cell 1 has 4 points but its VTK type 5 needs 3"}},
      {"an unknown type", vtu_replaced(ascii, "type=\"Float64\"", "type=\"Float128\""), {"unsupported type 'Float128'"}},
      {"float connectivity", vtu_replaced(ascii, "type=\"Int64\" Name=\"connectivity\"", "type=\"Float64\" Name=\"connectivity\""),
       {"an integer type"}},
      {"an unknown format", vtu_replaced(ascii, "format=\"ascii\"", "format=\"hex\""), {"unsupported format 'hex'"}},
      {"LZ4", vtu_replaced(test::vtu_test_text(two_tet_content(), zlib), "vtkZLibDataCompressor", "vtkLZ4DataCompressor"),
       {"compressed with vtkLZ4DataCompressor"}},
      {"a bad byte order", vtu_replaced(ascii, "LittleEndian", "MiddleEndian"), {"unsupported byte_order 'MiddleEndian'"}},
      {"a bad header type", vtu_replaced(ascii, "byte_order", "header_type=\"UInt16\" byte_order"), {"unsupported header_type 'UInt16'"}},
      {"bad base64", vtu_replaced(kTwoTetBinary, "QAAAAA==AAAA", "QAAAAA==AA*A"), {"'connectivity'", "bad base64: '*'"}},
      {"base64 cut short", vtu_replaced(kTwoTetBinary, "EAAAAA==BAAAAAAAAAAIAAAAAAAAAA==", "EAAAAA==BAAAAAAAAAAIAAA"),
       {"'offsets'", "truncated", "its header declares 16 bytes of data, more than the file holds"}},
      {"a header of a terabyte", with_binary_points(test::vtu_base64(header_of_terabytes), uint64),
       {"'Points'", "it holds 137438953472 values, but NumberOfPoints x 3 calls for 15"}},
      {"a region array's header of 4e9 bytes", vtu_replaced(kTwoTetBinary, "CAAAAA==AwAAAAcAAAA=", test::vtu_base64(header_of_4e9)),
       {"'CellEntityIds' of <CellData>", "its header declares 4000000000 bytes of data, more than the file holds"}},
      {"a zlib stream that fails", with_binary_points(test::vtu_base64(zlib_garbage + std::string(10, 'x')), zlib),
       {"'Points'", "block 0 of its zlib data", "zlib cannot decompress it"}},
      {"a zlib header of 4e9 blocks", with_binary_points(test::vtu_base64(zlib_blocks), zlib),
       {"'Points'", "4000000000"}},
      {"an offset past the appended data", vtu_replaced(appended_text, "offset=\"0\"", "offset=\"100000\""),
       {"offset 100000 is past the end of the appended data"}},
      {"appended without AppendedData", vtu_replaced(ascii, "format=\"ascii\"", "format=\"appended\" offset=\"0\""),
       {"the file has no <AppendedData>"}},
      {"appended data cut short", appended_text.substr(0, appended_text.find("</AppendedData>") - 20),
       {"no closing </AppendedData>"}},
      {"appended data without the file's closing tag", appended_text.substr(0, appended_text.find("</VTKFile>")),
       {"not well-formed XML"}},
      {"appended data without its '_'", vtu_replaced(appended_text, "\n   _", "\n   "), {"does not start with '_'"}},
      {"an unknown appended encoding", vtu_replaced(appended_text, "encoding=\"raw\"", "encoding=\"hex\""),
       {"unsupported <AppendedData> encoding 'hex'"}},
  };
}

TEST_F(IoVtuReader, BadFilesAreErrorsNamingTheFileAndTheReason) {
  for (const auto& [what, text, words] : bad_vtus()) {
    SCOPED_TRACE(what);
    test::expect_read_error(save("bad.vtu", text), words);
  }
}

TEST_F(IoVtuReader, EveryCutOfAFileIsAnErrorOrTheWholeMesh) {
  // Every prefix of a file in each encoding: an error or (cut after the closing tag) the mesh.
  for (const auto& [name, layout] : vtu_encodings()) {
    SCOPED_TRACE(name);
    const std::string text = test::vtu_test_text(two_tet_content(), layout);
    const std::size_t end = text.rfind("</VTKFile>");
    for (std::size_t n = 0; n < end; n += 7) {
      try {
        read_mesh(save("cut.vtu", text.substr(0, n)));
        ADD_FAILURE() << "a file cut at " << n << " of " << text.size() << " bytes was read";
      } catch (const MeshFileError& e) {
        EXPECT_TRUE(std::string(e.what()).starts_with((dir / "cut.vtu").string() + ": ")) << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace meshswap::io
