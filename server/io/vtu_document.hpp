#pragma once
// The elements of a .vtu file (VTK XML UnstructuredGrid) that a mesh is made of, as parse_vtu_xml
// (vtu_xml.cpp) finds them with expat (internal to io/). Attributes are kept as written, to
// be read and judged by vtu_content; nothing here checks a count.
//   <VTKFile type="UnstructuredGrid" byte_order header_type compressor>
//     <UnstructuredGrid><Piece NumberOfPoints NumberOfCells>
//       <Points> <DataArray NumberOfComponents="3"> </Points>
//       <Cells> DataArrays connectivity, offsets, types </Cells>
//       <CellData> DataArrays </CellData>            (<PointData>, <FieldData>: not kept)
//   </Piece></UnstructuredGrid>
//   <AppendedData encoding="raw|base64">_bytes</AppendedData></VTKFile>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace meshswap::io::detail {

/// A <DataArray>: its attributes ("" where absent) and the text directly inside it (numbers
/// for format="ascii", base64 for "binary"; nothing for "appended").
struct VtuDataArray {
  std::string name, type, format, components, tuples, offset;
  std::string section;   ///< "Points", "Cells", "CellData": where it stands, for messages
  std::size_t line = 0;  ///< of its start tag
  std::string text;

  /// "the DataArray 'offsets' of <Cells> (line 12)", for messages.
  std::string label() const;
};

struct VtuPiece {
  std::string points, cells;  ///< NumberOfPoints, NumberOfCells as written
  std::size_t line = 0;
  bool has_points = false, has_cells = false;  ///< the <Points>, <Cells> elements
  std::vector<VtuDataArray> point_arrays, cell_arrays, cell_data;
};

struct VtuDocument {
  std::string type, byte_order, header_type, compressor;  ///< VTKFile's attributes
  std::vector<VtuPiece> pieces;                            ///< of <UnstructuredGrid>
  bool has_appended = false;
  std::string appended_encoding;  ///< AppendedData's encoding attribute
  std::string_view appended;      ///< the bytes after its '_' up to </AppendedData>: into the file's bytes
};

/// The document in `bytes`; MeshFileError(file, reason) for XML that is not well formed, a
/// root that is not <VTKFile>, or an <AppendedData> without its '_' or its closing tag.
VtuDocument parse_vtu_xml(std::string_view bytes, const std::filesystem::path& file);

}  // namespace meshswap::io::detail
