// check_vtk_structure: the counts of a legacy ASCII UNSTRUCTURED_GRID must be satisfied.
//   # vtk DataFile Version x.y / title / ASCII / DATASET UNSTRUCTURED_GRID
//   POINTS n type      3n numbers
//   CELLS n size       n x (k i1 .. ik), size = sum of (1 + k)
//   CELL_TYPES n       n integers (n = the number of cells)
//   CELL_DATA / POINT_DATA ...   attributes, not checked (gmsh ignores them)
// gmsh 4.8 crashes (segmentation fault) on a point index out of range and on a cell with
// fewer points than its type needs, so those are checked too: indices in [0, points), and
// every cell of a fixed-size type (the table below) with exactly that many points.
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

class VtkScanner {
 public:
  VtkScanner(std::string_view bytes, const std::filesystem::path& file) : bytes_(bytes), in_(bytes), file_(file) {}

  void run() {
    if (!bytes_.starts_with("# vtk DataFile")) fail("not a legacy VTK file (no '# vtk DataFile' header)");
    in_.skip_line();
    in_.skip_line();  // title
    if (in_.token() != "ASCII") return;  // binary: gmsh reads fixed-size blocks and fails when short
    if (in_.token() != "DATASET" || in_.token() != "UNSTRUCTURED_GRID") return;
    std::int64_t cells = -1;
    bool types = false;
    while (!in_.at_end()) {
      const auto keyword = in_.token();
      if (keyword == "POINTS") points();
      else if (keyword == "CELLS") cells = cell_list();
      else if (keyword == "CELL_TYPES") types = cell_types(cells);
      else break;  // attribute data
    }
    if (cells < 0) fail("truncated: no CELLS section");
    if (!types) fail("truncated: no CELL_TYPES section");
  }

 private:
  void points() {
    const auto n = count("POINTS");
    points_ = n;
    in_.token();  // data type
    for (std::int64_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) number("POINTS", "points", n, i);
    expect_section_end("POINTS", "points", n);
  }

  std::int64_t cell_list() {
    const auto n = count("CELLS");
    const auto size = count("CELLS");
    std::int64_t held = 0;
    sizes_.clear();
    for (std::int64_t i = 0; i < n; ++i) {
      const auto k = integer("CELLS", "cells", n, i);
      for (std::int64_t j = 0; j < k; ++j) point_index(integer("CELLS", "cells", n, i), i);
      held += 1 + k;
      sizes_.push_back(k);
    }
    expect_section_end("CELLS", "cells", n);
    if (held != size)
      fail("CELLS declares a size of " + std::to_string(size) + " integers but its " + std::to_string(n) +
           " cells hold " + std::to_string(held));
    return n;
  }

  bool cell_types(std::int64_t cells) {
    const auto n = count("CELL_TYPES");
    if (cells < 0) fail("CELL_TYPES comes before CELLS");
    if (n != cells) fail("CELL_TYPES lists " + std::to_string(n) + " types for " + std::to_string(cells) + " cells");
    for (std::int64_t i = 0; i < n; ++i) {
      const auto type = integer("CELL_TYPES", "types", n, i);
      const int needed = points_of_type(type);
      if (needed == 0) fail("unsupported VTK cell type " + std::to_string(type) + " (cell " + std::to_string(i) + ")");
      if (needed != sizes_[static_cast<std::size_t>(i)])
        fail("cell " + std::to_string(i) + " has " + std::to_string(sizes_[static_cast<std::size_t>(i)]) +
             " points but its VTK type " + std::to_string(type) + " needs " + std::to_string(needed));
    }
    expect_section_end("CELL_TYPES", "types", n);
    return true;
  }

  void point_index(std::int64_t index, std::int64_t cell) {
    if (index >= 0 && index < points_) return;
    fail("cell " + std::to_string(cell) + " names point " + std::to_string(index) + ", but there are " +
         std::to_string(points_) + " points (0-based)");
  }

  std::int64_t count(const char* section) {
    const auto t = in_.token();
    const auto v = parse_integer(t);
    if (!v || *v < 0) fail(std::string(section) + ": expected a count, found '" + excerpt(t) + "'");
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
  std::int64_t points_ = 0;
  std::vector<std::int64_t> sizes_;  ///< points per cell
  TextScanner in_;
  const std::filesystem::path& file_;
};

}  // namespace

void check_vtk_structure(std::string_view bytes, const std::filesystem::path& file) { VtkScanner(bytes, file).run(); }

}  // namespace meshswap::io::detail
