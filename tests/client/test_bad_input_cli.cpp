// Bad mesh files through the command line, one table: exit code 3, a message on stderr that
// names the file and the reason, no output file (nor a temporary) created, and an output
// file that existed before left as it was. Each run is under a limit on virtual memory, so
// an attempt to allocate what a lying count asks for fails the test, not the machine.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>

#include "run_cli.hpp"

namespace meshswap::testing {
namespace {

/// The unit tet (0,0,0) (1,0,0) (0,1,0) (0,0,1) in the text formats, with NODES and ELEMENTS
/// (msh 2.2), POINTS and CELLS (.vtk), VERTICES and TETS (.mesh) in place of their counts.
constexpr const char* kMsh22 =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\nNODES\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n"
    "$Elements\nELEMENTS\n1 4 2 0 1 1 2 3 4\n$EndElements\n";
constexpr const char* kVtk =
    "# vtk DataFile Version 2.0\ntet\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS POINTS double\n0 0 0\n1 0 0\n0 1 0\n"
    "0 0 1\nCELLS CELLS 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n";
/// The unit tet in VTK 5.1's layout (OFFSETS and CONNECTIVITY arrays), as meshio writes it.
constexpr const char* kVtk51 =
    "# vtk DataFile Version 5.1\ntet\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0\n1 0 0\n0 1 0\n"
    "0 0 1\nCELLS 2 4\nOFFSETS vtktypeint64\n0 4\nCONNECTIVITY vtktypeint64\n0 1 2 3\nCELL_TYPES 1\n10\n";
/// The unit tet as a .vtu (VTK XML), ascii, with POINTS and CELLS in place of its counts.
constexpr const char* kVtu =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
    "<UnstructuredGrid><Piece NumberOfPoints=\"POINTS\" NumberOfCells=\"CELLS\">\n<Points>\n"
    "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray>\n"
    "</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>\n"
    "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>\n"
    "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray>\n</Cells>\n"
    "</Piece></UnstructuredGrid>\n</VTKFile>\n";
constexpr const char* kMedit =
    "MeshVersionFormatted 2\nDimension 3\nVertices\nVERTICES\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
    "Tetrahedra\nTETS\n1 2 3 4 1\nEnd\n";

std::string replaced(std::string text, const std::vector<std::pair<std::string, std::string>>& edits) {
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    if (at == std::string::npos) {
      ADD_FAILURE() << "no '" << from << "' in the fixture";
      continue;
    }
    text.replace(at, from.size(), to);
  }
  return text;
}

std::string msh22(const std::string& nodes = "4", const std::string& elements = "1") {
  return replaced(kMsh22, {{"NODES", nodes}, {"ELEMENTS", elements}});
}
std::string vtk(const std::string& points = "4", const std::string& cells = "1") {
  return replaced(kVtk, {{"POINTS double", points + " double"}, {"CELLS CELLS", "CELLS " + cells}});
}
std::string vtu(const std::string& points = "4", const std::string& cells = "1") {
  return replaced(kVtu, {{"POINTS", points}, {"CELLS", cells}});
}
std::string medit(const std::string& vertices = "4", const std::string& tets = "1") {
  return replaced(kMedit, {{"VERTICES", vertices}, {"TETS", tets}});
}

/// msh 2.2 text of the nodes (x y z each) and the elements (type, entity tag, 1-based nodes).
std::string msh22_of(const std::vector<std::array<double, 3>>& nodes,
                     const std::vector<std::tuple<int, int, std::vector<int>>>& elements) {
  std::string t = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + std::to_string(nodes.size()) + "\n";
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    char line[128];
    std::snprintf(line, sizeof line, "%zu %.17g %.17g %.17g\n", i + 1, nodes[i][0], nodes[i][1], nodes[i][2]);
    t += line;
  }
  t += "$EndNodes\n$Elements\n" + std::to_string(elements.size()) + "\n";
  int tag = 0;
  for (const auto& [type, entity, vertices] : elements) {
    t += std::to_string(++tag) + " " + std::to_string(type) + " 2 0 " + std::to_string(entity);
    for (const int v : vertices) t += " " + std::to_string(v);
    t += "\n";
  }
  return t + "$EndElements\n";
}

/// The unit tet as a binary msh 2.2 file (little-endian, as gmsh writes it on this machine).
std::string binary_msh22() {
  std::string t = "$MeshFormat\n2.2 1 8\n";
  auto put = [&t](const auto& v) { t.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(std::int32_t{1});
  t += "\n$EndMeshFormat\n$Nodes\n4\n";
  const double xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (std::int32_t i = 0; i < 4; ++i) {
    put(std::int32_t{i + 1});
    for (const double x : xyz[i]) put(x);
  }
  t += "\n$EndNodes\n$Elements\n1\n";
  for (const std::int32_t v : {4, 1, 2, /* element: */ 1, 0, 1, 1, 2, 3, 4}) put(v);
  return t + "\n$EndElements\n";
}

std::string random_bytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (auto& c : s) c = static_cast<char>(rng() & 0xff);
  return s;
}

struct BadInput {
  const char* name;        ///< the test's name
  const char* file;        ///< the input's file name (its extension chooses the reader)
  std::optional<std::string> content;  ///< nullopt: a directory of that name
  std::vector<std::string> words;      ///< each must be in the message
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

const std::vector<BadInput>& bad_inputs() {
  static const std::vector<BadInput> table = [] {
    const std::string tet22 = msh22();
    const std::vector<std::array<double, 3>> tet{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    auto with = [&](std::vector<std::array<double, 3>> extra) {
      auto v = tet;
      v.insert(v.end(), extra.begin(), extra.end());
      return v;
    };
    const std::string bin = binary_msh22();
    return std::vector<BadInput>{
        // ---- files that are not what they say, or nothing at all
        {"MissingFile", "missing.msh", std::string("\x01"), {"does not exist"}},  // content: see the test
        {"Directory", "folder.msh", std::nullopt, {"not a regular file"}},
        {"UnknownExtension", "tet.stl", tet22, {"unknown mesh file extension '.stl'"}},
        {"EmptyMshFile", "empty.msh", std::string(), {"does not start with $MeshFormat"}},
        {"EmptyVtkFile", "empty.vtk", std::string(), {"not a legacy VTK file"}},
        {"EmptyMeditFile", "empty.mesh", std::string(), {"truncated", "End keyword"}},
        {"EmptyVtuFile", "empty.vtu", std::string(), {"not well-formed XML"}},
        {"RandomBytesVtu", "noise.vtu", random_bytes(4096, 4), {"not well-formed XML"}},
        {"VtuOfAnotherType", "poly.vtu", replaced(vtu(), {{"\"UnstructuredGrid\"", "\"PolyData\""}}), {"of type 'PolyData'"}},
        {"RandomBytesMsh", "noise.msh", random_bytes(4096, 1), {"does not start with $MeshFormat"}},
        {"RandomBytesVtk", "noise.vtk", random_bytes(4096, 2), {"not a legacy VTK file"}},
        {"RandomBytesMedit", "noise.mesh", "MeshVersionFormatted 2\n" + random_bytes(4096, 3), {"Medit"}},
        // ---- truncated
        {"Msh22CutInNodes", "cut.msh", tet22.substr(0, tet22.find("0 1 0")), {"truncated", "$Nodes"}},
        {"Msh22WithoutClosingLine", "cut.msh", tet22.substr(0, tet22.rfind("$End")), {"truncated", "$EndElements"}},
        {"BinaryMsh22CutInNodes", "cut.msh", bin.substr(0, bin.find("$EndNodes") - 20), {"truncated", "$Nodes"}},
        {"BinaryMsh22CutInElements", "cut.msh", bin.substr(0, bin.find("$EndElements") - 3), {"truncated", "$Elements"}},
        {"VtkCutInCells", "cut.vtk", vtk().substr(0, vtk().find("4 0 1 2 3") + 5), {"truncated", "CELLS"}},
        {"MeditWithoutEnd", "cut.mesh", medit().substr(0, medit().find("End")), {"truncated", "End keyword"}},
        {"VtuCutInCells", "cut.vtu", vtu().substr(0, vtu().find("0 1 2 3") + 5), {"not well-formed XML"}},
        {"VtuWithoutCells", "nocells.vtu", replaced(vtu(), {{"<Cells>", "<Cell>"}, {"</Cells>", "</Cell>"}}), {"has no <Cells>"}},
        // ---- wrong counts
        {"Msh22NodeCountAbove", "count.msh", msh22("5"), {"declares 5 nodes but holds only 4"}},
        {"Msh22NodeCountBelow", "count.msh", msh22("3"), {"$Nodes section holds more than it declares (3 nodes)"}},
        {"Msh22ElementCountBelow", "count.msh", msh22("4", "0"), {"$Elements section holds more than it declares"}},
        {"VtkPointCountAbove", "count.vtk", vtk("5"), {"declares 5 points but holds only 4"}},
        {"VtkCellCountAbove", "count.vtk", vtk("4", "2"), {"truncated CELLS section", "declares 2 cells but holds only 1"}},
        {"MeditTetCountAbove", "count.mesh", medit("4", "2"), {"declares 2 entries but holds only 1"}},
        {"VtuPointCountAbove", "count.vtu", vtu("5"), {"holds only 12 of the 15 values NumberOfPoints x 3 calls for"}},
        {"VtuCellCountAbove", "count.vtu", vtu("4", "2"), {"'offsets'", "holds only 1 of the 2 values NumberOfCells calls for"}},
        {"VtuOffsetsPastTheConnectivity", "offsets.vtu", replaced(vtu(), {{">4<", ">5<"}, {">10<", ">7<"}}),
         {"'connectivity'", "holds only 4 of the 5 values the last offset calls for"}},
        // ---- counts that would allocate terabytes (each run is under a memory limit)
        {"Msh22NodeCountTera", "huge.msh", msh22("1000000000000"), {"declares 1000000000000 nodes but holds only 4"}},
        {"Msh22NodeCount2To63Minus1", "huge.msh", msh22("9223372036854775807"), {"declares 9223372036854775807 nodes"}},
        {"Msh22NodeCount2To63", "huge.msh", msh22("9223372036854775808"), {"expected an integer", "9223372036854775808"}},
        {"Msh22ElementCountTera", "huge.msh", msh22("4", "1000000000000"), {"declares 1000000000000 elements"}},
        {"Msh22NodeCountWrapsTo32Bits", "huge.msh", msh22("4294967300"), {"declares 4294967300 nodes but holds only 4"}},
        {"VtkPointCountTera", "huge.vtk", vtk("1000000000000"), {"declares 1000000000000 points but holds only 4"}},
        {"VtkPointCount2To63Minus1", "huge.vtk", vtk("9223372036854775807"), {"declares 9223372036854775807 points"}},
        {"VtkCellCountTera", "huge.vtk", vtk("4", "1000000000000"), {"declares 1000000000000 cells but holds only 1"}},
        {"MeditVertexCountTera", "huge.mesh", medit("1000000000000"), {"declares 1000000000000 entries"}},
        {"MeditTetCount2To63Minus1", "huge.mesh", medit("4", "9223372036854775807"), {"declares 9223372036854775807 entries"}},
        {"VtuPointCountTera", "huge.vtu", vtu("1000000000000"), {"NumberOfPoints is 1000000000000, more than meshswap reads"}},
        {"VtuCellCountTwoBillion", "huge.vtu", vtu("4", "2000000000"), {"holds only 1 of the 2000000000 values"}},
        {"VtuBinaryHeaderOfFourGigabytes", "header.vtu",
         replaced(vtu(), {{"format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1", "format=\"binary\">+P///w=="}}),
         {"holds 536870911 values, but NumberOfPoints x 3 calls for 12"}},
        {"VtuZlibHeaderOfFourBillionBlocks", "blocks.vtu",
         replaced(vtu(), {{"byte_order", "compressor=\"vtkZLibDataCompressor\" byte_order"},
                          {"format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1", "format=\"binary\">AChr7ggAAAAIAAAA"}}),
         {"truncated: its zlib header declares 4000000000 blocks"}},
        // ---- faults on which gmsh 4.8 alone crashes or asks for gigabytes
        {"Msh41NodeTagBeyondInt", "tag.msh",
         "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 2147483648\n3 1 0 4\n1\n2\n3\n2147483648\n0 0 0\n1 0 0\n"
         "0 1 0\n0 0 1\n$EndNodes\n$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 2147483648\n$EndElements\n",
         {"node tag 2147483648 in $Nodes is out of range"}},
        {"BinaryVtkPointCountTwoBillion", "points.vtk",
         "# vtk DataFile Version 2.0\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 2000000000 double\n" + std::string(96, '\0'),
         {"truncated POINTS section: it declares 2000000000 points"}},
        {"PolydataPolygonOf200Points", "poly.vtk",
         [] {
           std::string t = "# vtk DataFile Version 2.0\np\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n0 0 0\n1 0 0\n0 1 0\n"
                           "POLYGONS 1 201\n200";
           for (int i = 0; i < 200; ++i) t += " " + std::to_string(i % 3);
           return t + "\n";
         }(),
         {"cell 0 has 200 points"}},
        // ---- bad numbers and indices
        {"NanCoordinate", "nan.msh", replaced(tet22, {{"3 0 1 0", "3 0 nan 0"}}), {"vertex 2 has a non-finite coordinate"}},
        {"InfiniteCoordinate", "inf.msh", replaced(tet22, {{"4 0 0 1", "4 0 0 -inf"}}), {"vertex 3 has a non-finite coordinate"}},
        {"VtkInfiniteCoordinate", "inf.vtk", replaced(vtk(), {{"0 1 0\n", "0 inf 0\n"}}), {"non-finite coordinate"}},
        {"VtkCoordinateBeyondDouble", "huge.vtk", replaced(vtk(), {{"0 1 0\n", "0 1e400 0\n"}}), {"non-finite coordinate"}},
        {"Msh22NodeOutOfRange", "index.msh", replaced(tet22, {{"1 2 3 4\n", "1 2 3 5\n"}}), {"element 1 names node 5, which the file does not define"}},
        {"VtkPointIndexOutOfRange", "index.vtk", replaced(vtk(), {{"4 0 1 2 3", "4 0 1 2 4"}}), {"cell 0 names point 4, but there are 4 points"}},
        {"VtkNegativePointIndex", "index.vtk", replaced(vtk(), {{"4 0 1 2 3", "4 0 1 -1 3"}}), {"cell 0 names point -1"}},
        {"VtuInfiniteCoordinate", "inf.vtu", replaced(vtu(), {{"0 1 0 0 0 1<", "0 inf 0 0 0 1<"}}), {"non-finite coordinate"}},
        {"VtuPointIndexOutOfRange", "index.vtu", replaced(vtu(), {{">0 1 2 3<", ">0 1 2 4<"}}), {"cell 0 names point 4, but there are 4 points"}},
        {"VtuBadBase64", "base64.vtu", replaced(vtu(), {{"format=\"ascii\">0 1 2 3", "format=\"binary\">IAAAAA==AAAAAAAAAAABAAAAAAAA*AIAAAAAAAAAAwAAAAAAAAA="}}), {"bad base64"}},
        {"VtuZlibStreamThatFails", "zlib.vtu",
         replaced(vtu(), {{"byte_order", "compressor=\"vtkZLibDataCompressor\" byte_order"},
                          {"format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1", "format=\"binary\">AQAAAGAAAABgAAAACgAAAHh4eHh4eHh4eHg="}}),
         {"block 0 of its zlib data", "zlib cannot decompress it"}},
        {"VtuOffsetPastTheAppendedData", "appended.vtu",
         replaced(vtu(), {{"format=\"ascii\">0 1 2 3</DataArray>", "format=\"appended\" offset=\"99\"/>"},
                          {"</VTKFile>", "<AppendedData encoding=\"raw\">\n_\x01\x02\n</AppendedData>\n</VTKFile>"}}),
         {"offset 99 is past the end of the appended data (3 bytes)"}},
        {"VtuUnknownType", "type.vtu", replaced(vtu(), {{"Float64", "Float16"}}), {"unsupported type 'Float16'"}},
        {"VtuUnknownFormat", "format.vtu", replaced(vtu(), {{"format=\"ascii\">0 1 2 3", "format=\"hex\">0 1 2 3"}}), {"unsupported format 'hex'"}},
        {"VtuLz4", "lz4.vtu", replaced(vtu(), {{"byte_order", "compressor=\"vtkLZ4DataCompressor\" byte_order"}}),
         {"compressed with vtkLZ4DataCompressor"}},
        {"VtuTwoPieces", "pieces.vtu",
         replaced(vtu(), {{"</UnstructuredGrid>", "<Piece NumberOfPoints=\"0\" NumberOfCells=\"0\"/></UnstructuredGrid>"}}),
         {"2 <Piece> elements"}},
        // ---- meshes that are not meshes of ours
        {"DuplicateCells", "dup.msh", msh22_of(with({{1, 1, 1}}), {{4, 1, {1, 2, 3, 4}}, {4, 1, {2, 3, 4, 5}}, {4, 1, {4, 2, 1, 3}}}),
         {"cells 0 and 2 are duplicates"}},
        {"FacetOnThreeCells", "three.msh",
         msh22_of(with({{0, 0, -1}, {0.2, 0.2, 2}}), {{4, 1, {1, 2, 3, 4}}, {4, 1, {1, 3, 2, 5}}, {4, 1, {1, 2, 3, 6}}}),
         {"facet (0 1 2) is on 3 cells (0, 1, 2)"}},
        {"ZeroVolumeTet", "flat.msh", msh22_of(with({{1, 1, 0}}), {{4, 1, {1, 2, 3, 4}}, {4, 1, {1, 2, 5, 3}}}),
         {"cell 1 (vertices 0 1 4 2) is flat (zero volume)"}},
        {"ZeroAreaTriangle", "flat.msh", msh22_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 2, 0}}, {{2, 1, {1, 2, 3}}, {2, 1, {3, 2, 4}}}),
         {"cell 1 (vertices 2 1 3) is flat (zero area)"}},
        {"Hexahedron", "hex.msh",
         msh22_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                  {{5, 1, {1, 2, 3, 4, 5, 6, 7, 8}}}),
         {"unsupported element type: 5 (Hexahedron 8)"}},
        {"TetsMixedWithAHexahedron", "mixed.msh",
         msh22_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {0, 0, 2}},
                  {{5, 1, {1, 2, 3, 4, 5, 6, 7, 8}}, {4, 1, {5, 6, 8, 9}}}),
         {"unsupported element type: 5 (Hexahedron 8)"}},
        {"TetsMixedWithQuadraticTets", "mixed.msh",
         msh22_of(with({{.5, 0, 0}, {.5, .5, 0}, {0, .5, 0}, {0, 0, .5}, {0, .5, .5}, {.5, 0, .5}, {1, 1, 1}}),
                  {{11, 1, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}}, {4, 1, {2, 3, 4, 11}}}),
         {"unsupported element type: 11 (Tetrahedron 10)"}},
        {"TrianglesOffThePlane", "tilted.msh", msh22_of({{0, 0, 0}, {1, 0, 0.5}, {0, 1, 0}}, {{2, 1, {1, 2, 3}}}),
         {"2D meshes must lie in the plane z = 0"}},
        {"VtuQuad", "quad.vtu", replaced(vtu(), {{">10<", ">9<"}}), {"unsupported element type", "Quadrilateral"}},
        {"VtkQuad", "quad.vtk",
         "# vtk DataFile Version 2.0\nq\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
         "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n9\n",
         {"unsupported element type", "Quadrilateral"}},
        // ---- the layouts other tools write: VTK 5.1's cell arrays, CGAL's facets listed twice
        {"Vtk51OffsetsNotFromZero", "offsets.vtk", replaced(kVtk51, {{"OFFSETS vtktypeint64\n0 4", "OFFSETS vtktypeint64\n1 4"}}),
         {"OFFSETS of CELLS starts at 1, not 0"}},
        {"Vtk51CutInConnectivity", "cut.vtk", std::string(kVtk51).substr(0, std::string(kVtk51).find("0 1 2 3") + 5),
         {"truncated", "CONNECTIVITY"}},
        {"Vtk51WithoutConnectivity", "noconn.vtk", replaced(kVtk51, {{"CONNECTIVITY", "CONNECTIONS"}}),
         {"must be followed by CONNECTIVITY"}},
        {"MeditCopiesWithDifferentReferencesOnTheBoundary", "copies.mesh",
         replaced(medit(), {{"Tetrahedra", "Triangles\n2\n1 2 3 1\n3 2 1 2\nTetrahedra"}}),
         {"facet (0 1 2) is listed 2 times with the references 1 and 2"}},
        {"EmptyMesh", "empty.msh", msh22("4", "0").replace(msh22("4", "0").find("1 4 2 0 1 1 2 3 4\n"), 18, ""),
         {"empty mesh", "no cells"}},
        {"OnlyLines", "lines.msh", replaced(tet22, {{"1 4 2 0 1 1 2 3 4", "1 1 2 0 1 1 2"}}), {"empty mesh"}},
        {"MeditWithoutVertices", "novertex.mesh", "MeshVersionFormatted 2\nDimension 3\nEnd\n", {"empty mesh"}},
    };
  }();
  return table;
}

/// Each run's virtual memory limit (ulimit -v, KiB): the command line needs some 0.5 GiB of
/// address space for its libraries; a count believed would ask for terabytes.
constexpr const char* kMemoryLimitKiB = "2000000";

/// run_cli(args) under the memory limit.
CliResult run_limited(const std::string& args) {
  return run_cli(args, std::string("ulimit -v ") + kMemoryLimitKiB + " && ");
}

class BadInputCli : public ::testing::TestWithParam<BadInput> {
 protected:
  /// The input written into dir, as the row says.
  std::filesystem::path input() {
    const BadInput& b = GetParam();
    const auto file = dir / b.file;
    if (!b.content) std::filesystem::create_directory(file);
    else if (std::string(b.name) != "MissingFile") std::ofstream(file, std::ios::binary) << *b.content;
    return file;
  }

  void expect_refused(const CliResult& r, const std::filesystem::path& in, const char* what) {
    EXPECT_EQ(r.exit_code, 3) << what << ": " << r.err;
    EXPECT_NE(r.err.find(in.string() + ": "), std::string::npos) << what << ": the message must name the file: " << r.err;
    for (const auto& w : GetParam().words) EXPECT_NE(r.err.find(w), std::string::npos) << what << ": '" << w << "' is not in: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << ": one line: " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }

  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  TempDir dir;
};

TEST_P(BadInputCli, IsRefusedWithExitCode3AndNoOutput) {
  // (meshswap stats reads through the same function: one command is enough.)
  const auto in = input();
  const std::string quoted = "'" + in.string() + "'";
  const auto before = files();

  const auto out = dir / "out.msh";
  expect_refused(run_limited("swap " + quoted + " '" + out.string() + "'"), in, "swap");
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(files(), before) << "no output file and no temporary file may be left";

  // An output file that exists already is left as it was (here: .vtk, another writer).
  const auto old = dir / "old.vtk";
  std::ofstream(old) << "previous contents";
  auto with_old = before;
  with_old.push_back("old.vtk");
  std::sort(with_old.begin(), with_old.end());
  expect_refused(run_limited("swap " + quoted + " '" + old.string() + "' --report '" + (dir / "r.json").string() + "'"), in,
                 "swap over an old file");
  EXPECT_EQ(slurp(old), "previous contents");
  EXPECT_EQ(files(), with_old) << "no report, no temporary";
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputCli, ::testing::ValuesIn(bad_inputs()),
                         [](const ::testing::TestParamInfo<BadInput>& i) { return std::string(i.param.name); });

// The fixtures above, unharmed, are good files: each fault in the table is the only one.
TEST(BadInputCliFixtures, TheUnharmedFixturesAreGoodFiles) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> good{
      {"tet.msh", msh22()}, {"tet.vtk", vtk()}, {"tet.mesh", medit()}, {"binary.msh", binary_msh22()},
      {"tet51.vtk", kVtk51}, {"tet.vtu", vtu()},
      {"copies.mesh", replaced(medit(), {{"Tetrahedra", "Triangles\n8\n1 2 3 1\n3 2 1 1\n1 2 4 1\n4 2 1 1\n2 3 4 1\n"
                                                      "4 3 2 1\n1 3 4 1\n4 3 1 1\nTetrahedra"}})},
      {"two.msh", msh22_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}}, {{4, 1, {1, 2, 3, 4}}, {4, 1, {2, 3, 4, 5}}})},
      {"square.msh", msh22_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{2, 1, {1, 2, 3}}, {2, 1, {3, 2, 4}}})}};
  for (const auto& [name, text] : good) {
    std::ofstream(dir / name, std::ios::binary) << text;
    const CliResult s = run_limited("stats '" + (dir / name).string() + "'");
    EXPECT_EQ(s.exit_code, 0) << name << ": " << s.err;
    const CliResult w = run_limited("swap '" + (dir / name).string() + "' '" + (dir / ("out-" + name)).string() + "'");
    EXPECT_EQ(w.exit_code, 0) << name << ": " << w.err;
    EXPECT_TRUE(std::filesystem::exists(dir / ("out-" + name))) << name;
  }
}

// An output that cannot be written: exit code 3 naming OUT, nothing left behind, an old file kept.
TEST(BadOutputCli, UnwritableOutputsAreRefusedAndLeaveNothing) {
  TempDir dir;
  const auto in = dir / "tet.msh";
  std::ofstream(in) << msh22();
  const std::filesystem::path dir_out = dir / "folder.msh";
  std::filesystem::create_directory(dir_out);
  std::ofstream(dir / "old.msh") << "previous contents";
  const std::vector<std::pair<std::filesystem::path, std::string>> outputs{
      {dir / "out.stl", "unknown mesh file extension '.stl'"},
      {dir / "no" / "such" / "out.msh", "cannot create a file in directory"},
      {dir_out, "cannot rename the finished file into place"}};
  for (const auto& [out, words] : outputs) {
    const CliResult r = run_limited("swap '" + in.string() + "' '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 3) << out << ": " << r.err;
    EXPECT_NE(r.err.find(out.string() + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  }
  // A report that cannot be written: exit code 3, and the report's error names the report.
  const auto report = dir / "missing" / "r.json";
  const CliResult r = run_limited("swap '" + in.string() + "' '" + (dir / "old.msh").string() + "' --report '" + report.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find(report.string()), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir / "old.msh"), "previous contents") << "the swap that could not report must not replace OUT";
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"folder.msh", "old.msh", "tet.msh"})) << "no temporary file may be left";
  EXPECT_TRUE(std::filesystem::is_directory(dir_out));
}

}  // namespace
}  // namespace meshswap::testing
