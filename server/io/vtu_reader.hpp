#pragma once
// read_vtu: a .vtu file (VTK XML UnstructuredGrid, as ParaView, VTK and meshio write it) read
// and checked in one pass, by our own reader (internal to io/): gmsh 4.8 reads no .vtu.
//   <VTKFile type="UnstructuredGrid" version byte_order="LittleEndian|BigEndian"
//            header_type="UInt32|UInt64" compressor="vtkZLibDataCompressor" (optional)>
//   one <Piece NumberOfPoints NumberOfCells> (a file of several pieces is an error: they
//   would be meshes side by side, their shared points not merged)
//     <Points>    one DataArray of 3 components, NumberOfPoints of them
//     <Cells>     DataArrays connectivity, offsets (the end of each cell's points:
//                 0 < o0 < o1 < ... = the connectivity's size), types, NumberOfCells each
//     <CellData>  the arrays of the region names (one component); others are not read
//     <PointData> not read
// DataArrays ascii, binary or appended, raw or base64, uncompressed or zlib (vtu_arrays.hpp),
// of types Int8 to UInt64, Float32, Float64. Cells, types and regions by the legacy reader's
// rules (vtk_reader.hpp: tets, else triangles; lower cells dropped; other types an error;
// regions from the first usable CellData array of kRegionArrayNames). Every fault is a
// MeshFileError naming the file, the element and its line; no count in the file is believed
// before the bytes for it are seen.
#include <filesystem>
#include <string_view>

#include "io/vtk_reader.hpp"

namespace meshswap::io::detail {

/// The mesh in `bytes`, the contents of `file`; MeshFileError(file, reason) if it is not such
/// a .vtu file.
VtkMesh read_vtu(std::string_view bytes, const std::filesystem::path& file);

}  // namespace meshswap::io::detail
