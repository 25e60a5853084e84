#pragma once
// read_vtk: a legacy VTK file parsed and checked in one pass, by our own reader (internal to
// io/): gmsh 4.8 reads neither version 5.x's cell arrays (it writes an empty mesh from them)
// nor CELL_DATA. ASCII or BINARY (big-endian), versions 2.0 to 5.1:
//   # vtk DataFile Version x.y / title / ASCII|BINARY / DATASET UNSTRUCTURED_GRID|POLYDATA
//   POINTS n type                  3n numbers (float, double or an integer type)
//   version < 5:  CELLS n size     n x (k i1 .. ik), size = sum of (1 + k); binary: int32
//   version >= 5: CELLS m size     OFFSETS type: m offsets 0 = o0 <= o1 <= .. <= o(m-1) = size
//                                  CONNECTIVITY type: size point indices; n = m - 1 cells
//   CELL_TYPES n                   n VTK types (UNSTRUCTURED_GRID)
//   POLYDATA: VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS in place of CELLS, either layout
//   CELL_DATA n / POINT_DATA n     SCALARS, FIELD, VECTORS, NORMALS, TENSORS, ... attributes
//   METADATA                       (version 5.x) skipped up to its closing empty line
// Every count must be satisfied by the data that follows (a count fits 32 bits in a binary
// file), every point index lie in [0, points), a cell have 1 to 20 points and as many as its
// type needs. Of the cells, the tetrahedra (VTK type 10) are the mesh, or without any the
// triangles (5); lower cells (vertices, lines, triangles of a 3D mesh) are dropped, as gmsh
// drops them; other types (quads, hexahedra, quadratic cells, ...) are an error.
//
// Regions: the first of the CELL_DATA arrays CellEntityIds (ours, VTK's), gmsh:geometrical,
// gmsh:physical, medit:ref (meshio's names) that has one integer from 1 to 2^31 - 1 per cell
// classifies the mesh's cells, region (dim, value). Without one, every cell is on (dim, 1).
// An array of those names whose values are not such tags is not used, and the reason is
// given in the result. The facets are not listed: read_mesh infers them.
#include <filesystem>
#include <string>
#include <string_view>

#include "io/mesh_data.hpp"

namespace meshswap::io::detail {

struct VtkMesh {
  MeshData mesh;                ///< vertices, cells, regions; no facets
  std::string regions_from;     ///< the CELL_DATA array the regions came from; empty: none
  std::string regions_section;  ///< where that array is: "CELL_DATA" (.vtk), "CellData" (.vtu)
  std::string regions_ignored;  ///< why an array of a region name was not used; empty: none was
};

/// The mesh in `bytes`, the contents of `file`; MeshFileError(file, reason) if the file is
/// not such a legacy VTK file.
VtkMesh read_vtk(std::string_view bytes, const std::filesystem::path& file);

}  // namespace meshswap::io::detail
