// check_medit_structure: every Medit keyword's count must be satisfied and the file must end
// with End. Each entry of a section is a fixed number of numbers:
//   Vertices n      n x (x y z ref)            (gmsh 4.8 reads x y z ref whatever Dimension says)
//   Edges n         n x (v1 v2 ref)            Triangles n   n x (v1 v2 v3 ref)
//   Tetrahedra n    n x (v1 v2 v3 v4 ref)      ... (table below)
#include <string>
#include <utility>

#include "io/file_structure.hpp"
#include "io/mesh_file_error.hpp"
#include "io/text_format.hpp"
#include "io/text_scanner.hpp"

namespace meshswap::io::detail {
namespace {

constexpr std::pair<std::string_view, int> kSections[] = {
    {"Vertices", 4},          {"Edges", 3},         {"Triangles", 4},       {"Quadrilaterals", 5},
    {"Tetrahedra", 5},        {"Hexahedra", 9},     {"Prisms", 7},          {"Pyramids", 6},
    {"EdgesP2", 4},           {"TrianglesP2", 7},   {"TetrahedraP2", 11},   {"QuadrilateralsQ2", 10},
    {"HexahedraQ2", 28},      {"Corners", 1},       {"RequiredVertices", 1}, {"Ridges", 1},
    {"RequiredEdges", 1},     {"RequiredTriangles", 1}, {"RequiredQuadrilaterals", 1},
    {"Normals", 3},           {"Tangents", 3},      {"NormalAtVertices", 2}, {"TangentAtVertices", 2},
    {"NormalAtTriangleVertices", 3}, {"NormalAtQuadrilateralVertices", 3}, {"TangentAtEdges", 3},
};

int entry_size(std::string_view keyword) {
  for (const auto& [name, size] : kSections)
    if (name == keyword) return size;
  return 0;
}

class MeditScanner {
 public:
  MeditScanner(std::string_view bytes, const std::filesystem::path& file) : in_(bytes, true), file_(file) {}

  void run() {
    while (!in_.at_end()) {
      const auto keyword = in_.token();
      if (keyword == "End") return;
      if (keyword == "MeshVersionFormatted") integer(keyword);
      else if (keyword == "Dimension") dimension();
      else if (const int size = entry_size(keyword); size > 0) section(keyword, size);
      else fail("unknown Medit keyword '" + excerpt(keyword) + "' at line " + std::to_string(in_.line()));
    }
    fail("truncated: the file ends without its End keyword");
  }

 private:
  void dimension() {
    const auto d = integer("Dimension");
    if (d == 3) return;
    fail("Medit files of Dimension " + std::to_string(d) +
         " are not supported (gmsh reads x y z ref per vertex: write 2D meshes as Dimension 3 with z = 0)");
  }

  void section(std::string_view keyword, int size) {
    const auto n = integer(keyword);
    for (std::int64_t i = 0; i < n; ++i)
      for (int k = 0; k < size; ++k) {
        const auto t = in_.token();
        if (t.empty())
          fail("truncated: the file ends inside " + std::string(keyword) + " (after " + std::to_string(i) + " of " +
               std::to_string(n) + " entries)");
        if (!is_number(t))
          fail("truncated " + std::string(keyword) + " section: it declares " + std::to_string(n) +
               " entries but holds only " + std::to_string(i) + " (found '" + excerpt(t) +
               "' at line " + std::to_string(in_.line()) + ")");
      }
    if (is_number(in_.peek()))
      fail(std::string(keyword) + " section holds more than the " + std::to_string(n) + " entries it declares (line " +
           std::to_string(in_.line()) + ")");
  }

  std::int64_t integer(std::string_view keyword) {
    const auto t = in_.token();
    const auto v = parse_integer(t);
    if (!v || *v < 0)
      fail(std::string(keyword) + ": expected a non-negative integer, found '" + excerpt(t) + "'");
    return *v;
  }

  [[noreturn]] void fail(const std::string& reason) const { throw MeshFileError(file_, reason); }

  TextScanner in_;
  const std::filesystem::path& file_;
};

}  // namespace

void check_medit_structure(std::string_view bytes, const std::filesystem::path& file) { MeditScanner(bytes, file).run(); }

}  // namespace meshswap::io::detail
