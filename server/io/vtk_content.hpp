#pragma once
// What a VTK file holds that a mesh is made of (internal to io/): read from a legacy file by
// parse_vtk (vtk_reader.cpp) or from a .vtu by vtu_content (vtu_content.cpp), turned into a
// mesh by mesh_of_vtk_content (vtk_mesh.cpp), one conversion for both.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "io/mesh_io.hpp"  // kRegionArrayNames
#include "io/vtk_reader.hpp"  // VtkMesh

namespace meshswap::io::detail {

/// Every cell's points and type checked by the reader that fills it: offsets start at 0 and
/// increase, every point index is below the point count, every cell fits its type
/// (vtk_cell_problem is empty).
struct VtkContent {
  std::vector<double> xyz;                ///< 3 per point
  std::vector<std::int64_t> offsets{0};   ///< cell c's points: connectivity[offsets[c] .. offsets[c+1])
  std::vector<std::uint32_t> connectivity;
  std::vector<int> types;                 ///< VTK cell type of each cell
  /// The cell data arrays of one component whose names may hold region tags, by name.
  std::map<std::string, std::vector<double>, std::less<>> region_arrays;

  std::size_t cell_count() const { return types.size(); }
};

VtkContent parse_vtk(std::string_view bytes, const std::filesystem::path& file);

/// The mesh of `content` (vtk_reader.hpp's rules: its tets, else its triangles; regions from
/// the first usable region array); `cell_data` names the arrays' section in regions_ignored
/// ("CELL_DATA", "CellData"). MeshFileError(file, reason) for a cell type it does not take.
VtkMesh mesh_of_vtk_content(const VtkContent& content, const std::filesystem::path& file, std::string_view cell_data);

}  // namespace meshswap::io::detail
