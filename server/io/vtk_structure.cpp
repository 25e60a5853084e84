// check_vtk_structure: the counts of a legacy UNSTRUCTURED_GRID or POLYDATA, ASCII or BINARY
// (big-endian), must be satisfied.
//   # vtk DataFile Version x.y / title / ASCII|BINARY / DATASET UNSTRUCTURED_GRID|POLYDATA
//   POINTS n float|double    3n numbers
//   CELLS n size             n x (k i1 .. ik), size = sum of (1 + k)   (POLYDATA: POLYGONS,
//                            LINES, VERTICES or TRIANGLE_STRIPS alike)
//   CELL_TYPES n             n integers (n = the number of cells; UNSTRUCTURED_GRID only)
//   CELL_DATA / POINT_DATA ...   attributes, not checked (gmsh ignores them)
// gmsh 4.8 believes the counts: it allocates for n points and n cells before reading them
// (2 x 10^9 points: 16 GB), and reads each cell's points into a buffer of 100 ints. It
// crashes (segmentation fault) on a point index out of range and on a cell with fewer points
// than its type needs. So the data must be there for every count (and a count fit an int, as
// gmsh reads it), indices be in [0, points), a cell have 1 to 20 points, and every cell of a
// fixed-size type (the table below) exactly that many.
#include <cstdint>
#include <string>
#include <vector>

#include "io/file_structure.hpp"
#include "io/mesh_file_error.hpp"
#include "io/text_format.hpp"
#include "io/text_scanner.hpp"

namespace meshswap::io::detail {
namespace {

/// Points of the VTK cell types of fixed size (vertex, line, triangle, pixel, quad, tetra,
/// voxel, hexahedron, wedge, pyramid, and the quadratic edge/triangle/quad/tetra/hexahedron).
int points_of_type(std::int64_t type) {
  switch (type) {
    case 1: return 1;
    case 3: return 2;
    case 5: return 3;
    case 8: case 9: case 10: return 4;
    case 11: case 12: return 8;
    case 13: return 6;
    case 14: return 5;
    case 21: return 3;
    case 22: return 6;
    case 23: return 8;
    case 24: return 10;
    case 25: return 20;
    default: return 0;
  }
}

/// Big-endian 32-bit integer at `p`.
std::int32_t big_endian_i32(const unsigned char* p) {
  return static_cast<std::int32_t>((std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
                                   std::uint32_t{p[3]});
}

/// The most points a cell may have (the largest fixed-size type: a 20-node hexahedron).
constexpr std::int64_t kMaxCellPoints = 20;

class VtkScanner {
 public:
  VtkScanner(std::string_view bytes, const std::filesystem::path& file) : bytes_(bytes), in_(bytes), file_(file) {}

  void run() {
    if (!bytes_.starts_with("# vtk DataFile")) fail("not a legacy VTK file (no '# vtk DataFile' header)");
    in_.skip_line();
    in_.skip_line();  // title
    const auto encoding = in_.token();
    if (encoding != "ASCII" && encoding != "BINARY")
      fail("expected ASCII or BINARY on line 3, found '" + excerpt(encoding) + "'");
    binary_ = encoding == "BINARY";
    const auto dataset = in_.token();
    const auto kind = in_.token();
    if (dataset != "DATASET" || (kind != "UNSTRUCTURED_GRID" && kind != "POLYDATA"))
      fail("unsupported VTK dataset '" + excerpt(std::string(dataset) + " " + std::string(kind)) +
           "' (gmsh reads DATASET UNSTRUCTURED_GRID and DATASET POLYDATA)");
    const bool unstructured = kind == "UNSTRUCTURED_GRID";
    std::int64_t cells = -1;
    bool types = false;
    while (!in_.at_end()) {
      const auto keyword = in_.token();
      if (keyword == "POINTS") points();
      else if (unstructured && keyword == "CELLS") cells = cell_list("CELLS");
      else if (unstructured && keyword == "CELL_TYPES") types = cell_types(cells);
      else if (!unstructured && cells < 0 && is_polydata_list(keyword)) cells = cell_list(std::string(keyword).c_str());
      else break;  // attribute data (gmsh reads only the first list of a POLYDATA)
    }
    if (cells < 0) fail(unstructured ? "truncated: no CELLS section" : "truncated: no POLYGONS section");
    if (unstructured && !types) fail("truncated: no CELL_TYPES section");
  }

 private:
  static bool is_polydata_list(std::string_view keyword) {
    return keyword == "POLYGONS" || keyword == "LINES" || keyword == "VERTICES" || keyword == "TRIANGLE_STRIPS";
  }

  void points() {
    const auto n = count("POINTS");
    points_ = n;
    const auto type = in_.token();
    if (type != "double" && type != "float")
      fail("POINTS of type '" + excerpt(type) + "' (gmsh reads float or double)");
    if (binary_) {
      binary_block("POINTS", "points", n, 3 * (type == "double" ? 8 : 4));
      return;
    }
    for (std::int64_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) number("POINTS", "points", n, i);
    expect_section_end("POINTS", "points", n);
  }

  std::int64_t cell_list(const char* section) {
    const auto n = count(section);
    const auto size = count(section);
    if (binary_) in_.skip_line();
    std::int64_t held = 0;
    sizes_.clear();
    for (std::int64_t i = 0; i < n; ++i) {
      const auto k = binary_ ? binary_int(section, "cells", n, i) : integer(section, "cells", n, i);
      if (k < 1 || k > kMaxCellPoints)
        fail("cell " + std::to_string(i) + " has " + std::to_string(k) + " points (1 to " + std::to_string(kMaxCellPoints) +
             " are read)");
      for (std::int64_t j = 0; j < k; ++j)
        point_index(binary_ ? binary_int(section, "cells", n, i) : integer(section, "cells", n, i), i);
      held += 1 + k;
      sizes_.push_back(k);
    }
    if (!binary_) expect_section_end(section, "cells", n);
    if (held != size)
      fail(std::string(section) + " declares a size of " + std::to_string(size) + " integers but its " + std::to_string(n) +
           " cells hold " + std::to_string(held));
    return n;
  }

  bool cell_types(std::int64_t cells) {
    const auto n = count("CELL_TYPES");
    if (cells < 0) fail("CELL_TYPES comes before CELLS");
    if (n != cells) fail("CELL_TYPES lists " + std::to_string(n) + " types for " + std::to_string(cells) + " cells");
    if (binary_) in_.skip_line();
    for (std::int64_t i = 0; i < n; ++i) {
      const auto type = binary_ ? binary_int("CELL_TYPES", "types", n, i) : integer("CELL_TYPES", "types", n, i);
      const int needed = points_of_type(type);
      if (needed == 0) fail("unsupported VTK cell type " + std::to_string(type) + " (cell " + std::to_string(i) + ")");
      if (needed != sizes_[static_cast<std::size_t>(i)])
        fail("cell " + std::to_string(i) + " has " + std::to_string(sizes_[static_cast<std::size_t>(i)]) +
             " points but its VTK type " + std::to_string(type) + " needs " + std::to_string(needed));
    }
    if (!binary_) expect_section_end("CELL_TYPES", "types", n);
    return true;
  }

  /// Binary data of `n` items of `item_bytes` each, from the line after the section's header.
  void binary_block(const char* section, const char* noun, std::int64_t n, std::int64_t item_bytes) {
    in_.skip_line();
    const auto bytes = static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(item_bytes);  // n <= INT32_MAX
    if (!in_.skip_bytes(bytes))
      fail("truncated " + std::string(section) + " section: it declares " + std::to_string(n) + " " + noun + " (" +
           std::to_string(bytes) + " bytes) but the file ends before");
  }

  std::int64_t binary_int(const char* section, const char* noun, std::int64_t n, std::int64_t i) {
    unsigned char b[4];
    if (!in_.read_raw(b, 4))
      fail("truncated: the file ends inside " + std::string(section) + " (after " + std::to_string(i) + " of " +
           std::to_string(n) + " " + noun + ")");
    return big_endian_i32(b);
  }

  void point_index(std::int64_t index, std::int64_t cell) {
    if (index >= 0 && index < points_) return;
    fail("cell " + std::to_string(cell) + " names point " + std::to_string(index) + ", but there are " +
         std::to_string(points_) + " points (0-based)");
  }

  /// A count, which gmsh reads as an int.
  std::int64_t count(const char* section) {
    const auto t = in_.token();
    const auto v = parse_integer(t);
    if (!v || *v < 0) fail(std::string(section) + ": expected a count, found '" + excerpt(t) + "'");
    if (*v > INT32_MAX && binary_)
      fail(std::string(section) + " declares " + std::to_string(*v) + ", more than gmsh reads (2147483647)");
    return *v;
  }

  std::string_view value(const char* section, const char* noun, std::int64_t n, std::int64_t i) {
    const auto t = in_.token();
    if (t.empty())
      fail("truncated: the file ends inside " + std::string(section) + " (after " + std::to_string(i) + " of " +
           std::to_string(n) + " " + noun + ")");
    return t;
  }

  void number(const char* section, const char* noun, std::int64_t n, std::int64_t i) {
    const auto t = value(section, noun, n, i);
    if (!is_number(t)) short_section(section, noun, n, i, t);
  }

  std::int64_t integer(const char* section, const char* noun, std::int64_t n, std::int64_t i) {
    const auto t = value(section, noun, n, i);
    const auto v = parse_integer(t);
    if (!v) short_section(section, noun, n, i, t);
    return *v;
  }

  [[noreturn]] void short_section(const char* section, const char* noun, std::int64_t n, std::int64_t i, std::string_view t) {
    fail("truncated " + std::string(section) + " section: it declares " + std::to_string(n) + " " + noun +
         " but holds only " + std::to_string(i) + " (found '" + excerpt(t) + "' at line " +
         std::to_string(in_.line()) + ")");
  }

  void expect_section_end(const char* section, const char* noun, std::int64_t n) {
    const auto next = in_.peek();
    if (next.empty() || !is_number(next)) return;
    fail(std::string(section) + " section holds more than the " + std::to_string(n) + " " + noun +
         " it declares (line " + std::to_string(in_.line()) + ")");
  }

  [[noreturn]] void fail(const std::string& reason) const { throw MeshFileError(file_, reason); }

  std::string_view bytes_;
  bool binary_ = false;
  std::int64_t points_ = 0;
  std::vector<std::int64_t> sizes_;  ///< points per cell
  TextScanner in_;
  const std::filesystem::path& file_;
};

}  // namespace

void check_vtk_structure(std::string_view bytes, const std::filesystem::path& file) { VtkScanner(bytes, file).run(); }

}  // namespace meshswap::io::detail
