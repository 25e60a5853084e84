// parse_vtk: the sections of a legacy VTK file, in the layouts vtk_reader.hpp draws.
#include <algorithm>
#include <charconv>
#include <string>

#include "io/text_format.hpp"
#include "io/vtk_cell_types.hpp"
#include "io/vtk_content.hpp"
#include "io/vtk_input.hpp"

namespace meshswap::io::detail {
namespace {

/// The VTK type of a POLYDATA list's cell of `k` points.
int polydata_type(std::string_view list, std::int64_t k) {
  if (list == "VERTICES") return k == 1 ? 1 : 2;
  if (list == "LINES") return k == 2 ? 3 : 4;
  if (list == "POLYGONS") return k == 3 ? 5 : k == 4 ? 9 : 7;
  return k == 3 ? 5 : 6;  // TRIANGLE_STRIPS
}

bool is_polydata_list(std::string_view keyword) {
  return keyword == "POLYGONS" || keyword == "LINES" || keyword == "VERTICES" || keyword == "TRIANGLE_STRIPS";
}

/// Attributes of n items each of which is `per_item` values after a "KEYWORD name type" header.
int values_per_item(std::string_view keyword) {
  if (keyword == "VECTORS" || keyword == "NORMALS") return 3;
  if (keyword == "TENSORS") return 9;
  if (keyword == "TENSORS6") return 6;
  if (keyword == "GLOBAL_IDS" || keyword == "PEDIGREE_IDS") return 1;
  return 0;
}

/// Major version of "# vtk DataFile Version x.y" (2 if it cannot be read).
int major_version(std::string_view header_line) {
  const auto at = header_line.find("Version");
  if (at == std::string_view::npos) return 2;
  auto rest = header_line.substr(at + 7);
  while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  int major = 2;
  std::from_chars(rest.data(), rest.data() + rest.size(), major);
  return major;
}

class VtkParser {
 public:
  VtkParser(std::string_view bytes, const std::filesystem::path& file) : bytes_(bytes), in_(bytes, file) {}

  VtkContent run() {
    header();
    while (!in_.at_end()) {
      const auto keyword = in_.token();
      if (keyword == "POINTS") points();
      else if (unstructured_ && keyword == "CELLS") cell_list("CELLS", {});
      else if (unstructured_ && keyword == "CELL_TYPES") cell_types();
      else if (!unstructured_ && is_polydata_list(keyword)) cell_list(std::string(keyword), keyword);
      else if (keyword == "METADATA") metadata();
      else if (keyword == "FIELD") field(false);
      else if (keyword == "CELL_DATA" || keyword == "POINT_DATA") {
        if (!attributes(keyword == "CELL_DATA")) break;
      } else break;  // nothing a mesh is made of follows
    }
    if (!cells_seen_)
      in_.fail(unstructured_ ? "truncated: no CELLS section"
                             : "truncated: no POLYGONS section (nor VERTICES, LINES or TRIANGLE_STRIPS)");
    if (unstructured_ && !types_seen_) in_.fail("truncated: no CELL_TYPES section");
    return std::move(out_);
  }

 private:
  void header() {
    if (!bytes_.starts_with("# vtk DataFile")) in_.fail("not a legacy VTK file (no '# vtk DataFile' header)");
    version_ = major_version(in_.rest_of_line());
    in_.skip_line();  // title
    const auto encoding = in_.token();
    if (encoding != "ASCII" && encoding != "BINARY")
      in_.fail("expected ASCII or BINARY on line 3, found '" + excerpt(encoding) + "'");
    in_.set_binary(encoding == "BINARY");
    const auto dataset = in_.token();
    const auto kind = in_.token();
    if (dataset != "DATASET" || (kind != "UNSTRUCTURED_GRID" && kind != "POLYDATA"))
      in_.fail("unsupported VTK dataset '" + excerpt(std::string(dataset) + " " + std::string(kind)) +
               "' (meshswap reads DATASET UNSTRUCTURED_GRID and DATASET POLYDATA)");
    unstructured_ = kind == "UNSTRUCTURED_GRID";
  }

  void points() {
    if (points_seen_) in_.fail("a second POINTS section (line " + std::to_string(in_.line()) + ")");
    const auto n = in_.count("POINTS");
    const VtkType& type = in_.type("POINTS");
    const VtkSection section{"POINTS", "points", n};
    in_.begin_array(section, type, n, 3);
    out_.xyz.reserve(3 * static_cast<std::size_t>(std::min<std::int64_t>(n, 1 << 20)));
    for_each_value(n, 3, [&](std::int64_t i) { out_.xyz.push_back(in_.real(section, type, i, 3)); });
    in_.end_array(section);
    if (n > INT32_MAX) in_.fail("POINTS declares " + std::to_string(n) + ", more than meshswap reads (2147483647)");
    points_ = n;
    points_seen_ = true;
  }

  /// CELLS (or a POLYDATA list): `polydata` is the list's keyword, empty for CELLS.
  void cell_list(const std::string& keyword, std::string_view polydata) {
    if (polydata.empty() && cells_seen_) in_.fail("a second CELLS section (line " + std::to_string(in_.line()) + ")");
    // Its header's two counts: cells (version < 5) or offsets (5.x), then integers in all.
    const auto items = in_.count(keyword);
    const auto size = in_.count(keyword);
    if (version_ >= 5) offsets_layout(keyword, items, size);
    else legacy_layout(keyword, items, size);
    if (!polydata.empty())
      for (std::size_t c = out_.types.size(); c + 1 < out_.offsets.size(); ++c)
        out_.types.push_back(polydata_type(polydata, out_.offsets[c + 1] - out_.offsets[c]));
    cells_seen_ = true;
  }

  /// Version < 5: n x (k i1 .. ik), of `size` integers in all.
  void legacy_layout(const std::string& keyword, std::int64_t n, std::int64_t size) {
    static const VtkType& int32 = *vtk_type("int");
    const VtkSection section{keyword, "cells", n};
    in_.begin_values();
    const std::int64_t before = out_.offsets.back();
    for (std::int64_t i = 0; i < n; ++i) {
      const auto k = cell_size(in_.integer(section, int32, i, 1), current_cell());
      for (std::int64_t j = 0; j < k; ++j)
        out_.connectivity.push_back(point_index(in_.integer(section, int32, i, 1), current_cell()));
      out_.offsets.push_back(out_.offsets.back() + k);
    }
    in_.end_array(section);
    const std::int64_t held = out_.offsets.back() - before + n;
    if (held != size)
      in_.fail(keyword + " declares a size of " + std::to_string(size) + " integers but its " + std::to_string(n) +
               " cells hold " + std::to_string(held));
  }

  /// Version >= 5: OFFSETS (m values) and CONNECTIVITY (size values), n = m - 1 cells.
  void offsets_layout(const std::string& keyword, std::int64_t m, std::int64_t size) {
    array_keyword(keyword, "OFFSETS");
    const VtkType& offset_type = in_.type("OFFSETS");
    const VtkSection offsets{"OFFSETS", "offsets", m};
    in_.begin_array(offsets, offset_type, m, 1);
    const std::int64_t base = out_.offsets.back(), first_cell = static_cast<std::int64_t>(out_.offsets.size()) - 1;
    std::int64_t last = 0;
    for (std::int64_t i = 0; i < m; ++i) {
      const auto o = in_.integer(offsets, offset_type, i, 1);
      if (i == 0 && o != 0) in_.fail("OFFSETS of " + keyword + " starts at " + std::to_string(o) + ", not 0");
      if (o < 0) in_.fail("OFFSETS of " + keyword + " holds a negative offset, " + std::to_string(o));
      if (i > 0) cell_size(o - last, first_cell + i - 1);  // both offsets >= 0: no overflow
      if (o > size)
        in_.fail("OFFSETS of " + keyword + " reaches " + std::to_string(o) + ", beyond the " + std::to_string(size) +
                 " point indices it declares");
      if (i > 0) out_.offsets.push_back(base + o);
      last = o;
    }
    in_.end_array(offsets);
    if (last != size)
      in_.fail(keyword + " declares " + std::to_string(size) + " point indices but its offsets end at " + std::to_string(last));
    array_keyword(keyword, "CONNECTIVITY");
    const VtkType& index_type = in_.type("CONNECTIVITY");
    const VtkSection connectivity{"CONNECTIVITY", "point indices", size};
    in_.begin_array(connectivity, index_type, size, 1);
    for (std::int64_t i = 0, cell = first_cell; i < size; ++i) {
      while (base + i >= out_.offsets[static_cast<std::size_t>(cell + 1)]) ++cell;
      out_.connectivity.push_back(point_index(in_.integer(connectivity, index_type, i, 1), cell));
    }
    in_.end_array(connectivity);
  }

  void array_keyword(const std::string& list, const char* expected) {
    const auto t = in_.token();
    if (t != expected)
      in_.fail(list + " of a version " + std::to_string(version_) + " file must be followed by " + expected + " (found '" +
               excerpt(t) + "' at line " + std::to_string(in_.line()) + ")");
  }

  void cell_types() {
    if (types_seen_) in_.fail("a second CELL_TYPES section (line " + std::to_string(in_.line()) + ")");
    const auto n = in_.count("CELL_TYPES");
    if (!cells_seen_) in_.fail("CELL_TYPES comes before CELLS");
    const auto cells = static_cast<std::int64_t>(out_.offsets.size()) - 1;
    if (n != cells) in_.fail("CELL_TYPES lists " + std::to_string(n) + " types for " + std::to_string(cells) + " cells");
    static const VtkType& int32 = *vtk_type("int");
    const VtkSection section{"CELL_TYPES", "types", n};
    in_.begin_array(section, int32, n, 1);
    for (std::int64_t i = 0; i < n; ++i) {
      const auto type = in_.integer(section, int32, i, 1);
      const auto k = out_.offsets[static_cast<std::size_t>(i + 1)] - out_.offsets[static_cast<std::size_t>(i)];
      if (const auto why = vtk_cell_problem(i, type, k); !why.empty()) in_.fail(why);
      out_.types.push_back(static_cast<int>(type));
    }
    in_.end_array(section);
    types_seen_ = true;
  }

  /// The attributes after CELL_DATA n or POINT_DATA n; false if one of them cannot be read
  /// past (a type this reader does not know): then nothing after it is read.
  bool attributes(bool cell_data) {
    const auto n = in_.count(cell_data ? "CELL_DATA" : "POINT_DATA");
    while (!in_.at_end()) {
      const auto keyword = in_.peek();
      if (keyword == "SCALARS") {
        in_.token();
        if (!scalars(n, cell_data)) return false;
      } else if (keyword == "FIELD") {
        in_.token();
        if (!field(cell_data)) return false;
      } else if (keyword == "METADATA") {
        in_.token();
        metadata();
      } else if (keyword == "LOOKUP_TABLE") {
        in_.token();
        in_.token();  // its name
        if (!skip_array("LOOKUP_TABLE", "entries", in_.count("LOOKUP_TABLE"), 4, *vtk_type(in_.binary() ? "unsigned_char" : "float")))
          return false;
      } else if (const int per = values_per_item(keyword); per > 0) {
        in_.token();
        in_.token();  // its name
        const VtkType* type = vtk_type(in_.token());
        if (!type || !skip_array(std::string(keyword), "values", n, per, *type)) return false;
      } else {
        return true;  // CELL_DATA, POINT_DATA or what the main loop decides on
      }
    }
    return true;
  }

  /// SCALARS name type [components] / LOOKUP_TABLE table / n x components values.
  bool scalars(std::int64_t n, bool cell_data) {
    const std::string name(in_.token());
    const VtkType* type = vtk_type(in_.token());
    if (!type) return false;
    std::int64_t components = 1;
    if (const auto c = parse_integer(in_.peek())) {
      in_.token();
      components = *c;
      if (components < 1 || components > 4) in_.fail("SCALARS " + excerpt(name) + " has " + std::to_string(components) + " components (1 to 4)");
    }
    if (in_.peek() == "LOOKUP_TABLE") in_.token(), in_.token();
    if (cell_data && components == 1 && is_region_name(name)) return read_region_array(name, "SCALARS", n, *type);
    return skip_array("SCALARS " + excerpt(name), "values", n, static_cast<int>(components), *type);
  }

  /// FIELD name k / k x (array components tuples type / values). In cell data, an array of
  /// one component and a region name is kept whatever its count (vtk_mesh says why one of
  /// the wrong count is not used).
  bool field(bool cell_data) {
    in_.token();  // the field's name
    const auto arrays = in_.count("FIELD");
    for (std::int64_t a = 0; a < arrays; ++a) {
      const std::string name(in_.token());
      if (name.empty()) in_.fail("truncated: the file ends inside FIELD (after " + std::to_string(a) + " of " + std::to_string(arrays) + " arrays)");
      const auto components = in_.count("FIELD array " + excerpt(name));
      const auto tuples = in_.count("FIELD array " + excerpt(name));
      const VtkType* type = vtk_type(in_.token());
      if (!type) return false;
      if (components < 1 || components > 64)
        in_.fail("FIELD array " + excerpt(name) + " has " + std::to_string(components) + " components (1 to 64)");
      const bool regions = cell_data && components == 1 && is_region_name(name);
      if (regions ? !read_region_array(name, "FIELD array", tuples, *type)
                  : !skip_array("FIELD array " + excerpt(name), "tuples", tuples, static_cast<int>(components), *type))
        return false;
      if (in_.peek() == "METADATA") in_.token(), metadata();
    }
    return true;
  }

  static bool is_region_name(std::string_view name) {
    return std::find(std::begin(kRegionArrayNames), std::end(kRegionArrayNames), name) != std::end(kRegionArrayNames);
  }

  bool read_region_array(const std::string& name, const char* what, std::int64_t n, const VtkType& type) {
    std::vector<double> values;
    values.reserve(static_cast<std::size_t>(std::min<std::int64_t>(n, 1 << 20)));
    if (!read_array({std::string(what) + " " + excerpt(name), "values", n}, 1, type, [&](double v) { values.push_back(v); }))
      return false;
    out_.region_arrays.emplace(name, std::move(values));
    return true;
  }

  /// Reads past n items of `per_item` values; false if the type cannot be read past.
  bool skip_array(const std::string& what, const char* noun, std::int64_t n, int per_item, const VtkType& type) {
    return read_array({what, noun, n}, per_item, type, [](double) {});
  }

  /// Gives take() each of the section's items x per_item values; false (nothing read) if
  /// the type cannot be read in this encoding.
  template <class Take>
  bool read_array(const VtkSection& section, int per_item, const VtkType& type, Take&& take) {
    if (type.bytes == 0 && in_.binary()) return false;
    in_.begin_array(section, type, section.declared, per_item);
    for_each_value(section.declared, per_item, [&](std::int64_t i) { take(in_.real(section, type, i, per_item)); });
    in_.end_array(section);
    return true;
  }

  /// METADATA: lines up to an empty one (or the end of the file, where the rest of the line
  /// is empty). Not at_end(): it skips whitespace, the empty line with it.
  void metadata() {
    in_.skip_line();
    for (;;) {
      const auto line = in_.rest_of_line();
      if (line.find_first_not_of(" \t\r") == std::string_view::npos) return;
    }
  }

  /// The number of the cell being read: the cells before it are complete.
  std::int64_t current_cell() const { return static_cast<std::int64_t>(out_.offsets.size()) - 1; }

  /// f(i) for the values i = 0 .. n * per - 1 of n items, without computing n * per (an
  /// ASCII count may be near 2^63: the data ends long before).
  template <class F>
  static void for_each_value(std::int64_t n, int per, F&& f) {
    for (std::int64_t item = 0; item < n; ++item)
      for (int k = 0; k < per; ++k) f(item * per + k);
  }

  std::int64_t cell_size(std::int64_t k, std::int64_t cell) {
    if (k < 1 || k > kMaxVtkCellPoints)
      in_.fail("cell " + std::to_string(cell) + " has " + std::to_string(k) + " points (1 to " +
               std::to_string(kMaxVtkCellPoints) + " are read)");
    return k;
  }

  std::uint32_t point_index(std::int64_t index, std::int64_t cell) {
    if (!points_seen_) in_.fail("CELLS comes before POINTS");
    if (index >= 0 && index < points_) return static_cast<std::uint32_t>(index);
    in_.fail("cell " + std::to_string(cell) + " names point " + std::to_string(index) + ", but there are " +
             std::to_string(points_) + " points (0-based)");
  }

  std::string_view bytes_;
  VtkInput in_;
  VtkContent out_;
  int version_ = 2;
  bool unstructured_ = true;
  bool points_seen_ = false, cells_seen_ = false, types_seen_ = false;
  std::int64_t points_ = 0;
};

}  // namespace

VtkContent parse_vtk(std::string_view bytes, const std::filesystem::path& file) { return VtkParser(bytes, file).run(); }

}  // namespace meshswap::io::detail
