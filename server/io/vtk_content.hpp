#pragma once
// What a legacy VTK file holds that a mesh is made of (internal to io/): read by
// parse_vtk (vtk_reader.cpp), turned into a mesh by vtk_mesh (vtk_mesh.cpp).
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "io/mesh_io.hpp"  // kRegionArrayNames

namespace meshswap::io::detail {

struct VtkContent {
  std::vector<double> xyz;                ///< 3 per point
  std::vector<std::int64_t> offsets{0};   ///< cell c's points: connectivity[offsets[c] .. offsets[c+1])
  std::vector<std::uint32_t> connectivity;
  std::vector<int> types;                 ///< VTK cell type of each cell
  /// The CELL_DATA arrays of one component whose names may hold region tags, by name.
  std::map<std::string, std::vector<double>, std::less<>> region_arrays;

  std::size_t cell_count() const { return types.size(); }
};

VtkContent parse_vtk(std::string_view bytes, const std::filesystem::path& file);

}  // namespace meshswap::io::detail
