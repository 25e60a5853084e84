// read_vtu: a .vtu document's arrays -> VtkContent, checked as vtu_reader.hpp states, and
// then the mesh, by the conversion the legacy reader uses (mesh_of_vtk_content).
#include <algorithm>
#include <cstdint>

#include "io/mesh_file_error.hpp"
#include "io/text_format.hpp"
#include "io/text_scanner.hpp"
#include "io/vtk_cell_types.hpp"
#include "io/vtk_content.hpp"
#include "io/vtu_arrays.hpp"
#include "io/vtu_document.hpp"
#include "io/vtu_reader.hpp"

namespace meshswap::io::detail {
namespace {

VtuEncoding vtu_encoding_of(const VtuDocument& doc, const std::filesystem::path& file) {
  VtuEncoding e;
  if (doc.byte_order == "BigEndian") e.big_endian = true;
  else if (!doc.byte_order.empty() && doc.byte_order != "LittleEndian")
    throw MeshFileError(file, "unsupported byte_order '" + excerpt(doc.byte_order) + "' (LittleEndian or BigEndian)");
  if (doc.header_type == "UInt64") e.header_bytes = 8;
  else if (!doc.header_type.empty() && doc.header_type != "UInt32")
    throw MeshFileError(file, "unsupported header_type '" + excerpt(doc.header_type) + "' (UInt32 or UInt64)");
  if (doc.compressor == "vtkZLibDataCompressor") e.zlib = true;
  else if (!doc.compressor.empty())
    throw MeshFileError(file, "compressed with " + excerpt(doc.compressor) +
                                  ", which meshswap does not read (it reads vtkZLibDataCompressor, or no compressor)");
  e.has_appended = doc.has_appended;
  if (doc.has_appended) {
    if (doc.appended_encoding != "raw" && doc.appended_encoding != "base64")
      throw MeshFileError(file, "unsupported <AppendedData> encoding '" + excerpt(doc.appended_encoding) + "' (raw or base64)");
    e.appended_base64 = doc.appended_encoding == "base64";
    e.appended = doc.appended;
  }
  return e;
}

const VtuPiece& the_piece(const VtuDocument& doc, const std::filesystem::path& file) {
  if (doc.type != "UnstructuredGrid")
    throw MeshFileError(file, "a VTK XML file of type '" + excerpt(doc.type) + "' (meshswap reads UnstructuredGrid, .vtu)");
  if (doc.pieces.empty()) throw MeshFileError(file, "no <Piece> in <UnstructuredGrid>: the file holds no mesh");
  if (doc.pieces.size() > 1)
    throw MeshFileError(file, std::to_string(doc.pieces.size()) + " <Piece> elements: meshswap reads a .vtu of one piece "
                              "(the pieces would be meshes side by side, their common points not merged)");
  return doc.pieces.front();
}

std::int64_t piece_count(const VtuPiece& piece, const std::string& text, const char* name, const std::filesystem::path& file) {
  const std::string where = "the <Piece> (line " + std::to_string(piece.line) + ")";
  if (text.empty()) throw MeshFileError(file, where + " has no " + name);
  const auto v = parse_integer(text);
  if (!v || *v < 0) throw MeshFileError(file, where + ": " + name + " is '" + excerpt(text) + "', not a count");
  if (*v > INT32_MAX)
    throw MeshFileError(file, where + ": " + name + " is " + std::to_string(*v) + ", more than meshswap reads (2147483647)");
  return *v;
}

const VtuDataArray& cells_array(const VtuPiece& piece, std::string_view name, const std::filesystem::path& file) {
  const auto it = std::find_if(piece.cell_arrays.begin(), piece.cell_arrays.end(), [&](const VtuDataArray& a) { return a.name == name; });
  if (it == piece.cell_arrays.end())
    throw MeshFileError(file, "<Cells> of the <Piece> (line " + std::to_string(piece.line) + ") has no DataArray named '" +
                                  std::string(name) + "'");
  return *it;
}

class VtuContentBuilder {
 public:
  VtuContentBuilder(const VtuDocument& doc, const std::filesystem::path& file)
      : file_(file), encoding_(vtu_encoding_of(doc, file)), piece_(the_piece(doc, file)),
        points_(piece_count(piece_, piece_.points, "NumberOfPoints", file)),
        cells_(piece_count(piece_, piece_.cells, "NumberOfCells", file)) {}

  VtkContent run() {
    points();
    cells();
    cell_data();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const VtuDataArray& array, const std::string& reason) const {
    throw MeshFileError(file_, array.label() + ": " + reason);
  }

  void points() {
    const std::string where = "the <Piece> (line " + std::to_string(piece_.line) + ")";
    if (!piece_.has_points) throw MeshFileError(file_, where + " has no <Points>");
    if (piece_.point_arrays.empty()) throw MeshFileError(file_, "the <Points> of " + where + " hold no DataArray");
    const VtuDataArray& array = piece_.point_arrays.front();
    if (array.components != "3")
      fail(array, "NumberOfComponents is '" + excerpt(array.components) + "', where points have 3");
    out_.xyz = vtu_reals(array, encoding_, VtuExpected{3 * points_, "NumberOfPoints x 3"}, file_);
  }

  /// offsets, then types (each cell's size known), then connectivity (its size known).
  void cells() {
    if (!piece_.has_cells) throw MeshFileError(file_, "the <Piece> (line " + std::to_string(piece_.line) + ") has no <Cells>");
    const VtuDataArray& offsets_array = cells_array(piece_, "offsets", file_);
    const VtuDataArray& types_array = cells_array(piece_, "types", file_);
    const VtuDataArray& connectivity_array = cells_array(piece_, "connectivity", file_);
    const VtuExpected per_cell{cells_, "NumberOfCells"};
    for (const std::int64_t end : vtu_integers(offsets_array, encoding_, per_cell, file_)) {
      const std::int64_t start = out_.offsets.back();
      if (end <= start)
        fail(offsets_array, "cell " + std::to_string(out_.offsets.size() - 1) + " ends at " + std::to_string(end) +
                                ", not after its start " + std::to_string(start) + " (offsets must increase)");
      out_.offsets.push_back(end);
    }
    const std::vector<std::int64_t> types = vtu_integers(types_array, encoding_, per_cell, file_);
    for (std::size_t c = 0; c < types.size(); ++c) {
      const std::int64_t size = out_.offsets[c + 1] - out_.offsets[c];
      if (const auto why = vtk_cell_problem(static_cast<std::int64_t>(c), types[c], size); !why.empty()) fail(types_array, why);
      out_.types.push_back(static_cast<int>(types[c]));
    }
    const VtuExpected indices{out_.offsets.back(), "the last offset"};
    const std::vector<std::int64_t> connectivity = vtu_integers(connectivity_array, encoding_, indices, file_);
    out_.connectivity.reserve(connectivity.size());
    for (std::size_t c = 0; c + 1 < out_.offsets.size(); ++c) {
      for (auto i = out_.offsets[c]; i < out_.offsets[c + 1]; ++i) {
        const std::int64_t point = connectivity[static_cast<std::size_t>(i)];
        if (point < 0 || point >= points_)
          fail(connectivity_array, "cell " + std::to_string(c) + " names point " + std::to_string(point) + ", but there are " +
                                       std::to_string(points_) + " points (0-based)");
        out_.connectivity.push_back(static_cast<std::uint32_t>(point));
      }
    }
  }

  /// The first array of each region name, of one component; the conversion says why one
  /// of the wrong length is not used.
  void cell_data() {
    for (const VtuDataArray& array : piece_.cell_data) {
      const bool region_name = std::find(std::begin(kRegionArrayNames), std::end(kRegionArrayNames), array.name) !=
                               std::end(kRegionArrayNames);
      const bool one_component = array.components.empty() || array.components == "1";
      if (!region_name || !one_component || out_.region_arrays.contains(array.name)) continue;
      out_.region_arrays.emplace(array.name, vtu_reals(array, encoding_, std::nullopt, file_));
    }
  }

  const std::filesystem::path& file_;
  const VtuEncoding encoding_;
  const VtuPiece& piece_;
  const std::int64_t points_, cells_;
  VtkContent out_;
};

}  // namespace

VtkMesh read_vtu(std::string_view bytes, const std::filesystem::path& file) {
  const VtuDocument doc = parse_vtu_xml(bytes, file);
  return mesh_of_vtk_content(VtuContentBuilder(doc, file).run(), file, "CellData");
}

}  // namespace meshswap::io::detail
