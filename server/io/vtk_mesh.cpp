// The content of a VTK file -> the mesh's cells and regions, by the rules of vtk_reader.hpp;
// for the legacy reader (parse_vtk) and the XML one (vtu_reader.hpp) alike.
#include <algorithm>
#include <cmath>
#include <string>

#include "io/text_format.hpp"
#include "io/vtk_content.hpp"
#include "io/vtk_reader.hpp"
#include "io/mesh_file_error.hpp"

namespace meshswap::io::detail {
namespace {

constexpr int kVtkVertex = 1, kVtkLine = 3, kVtkTriangle = 5, kVtkTetrahedron = 10;

std::string type_name(int type) {
  switch (type) {
    case 2: return "poly-vertex";
    case 4: return "poly-line";
    case 6: return "triangle strip";
    case 7: return "polygon";
    case 8: return "pixel";
    case 9: return "Quadrilateral";
    case 11: return "voxel";
    case 12: return "Hexahedron";
    case 13: return "wedge";
    case 14: return "pyramid";
    case 21: return "quadratic edge";
    case 22: return "quadratic triangle";
    case 23: return "quadratic quadrilateral";
    case 24: return "quadratic tetrahedron";
    case 25: return "quadratic hexahedron";
    default: return "unknown";
  }
}

int mesh_dimension(const VtkContent& content, const std::filesystem::path& file) {
  for (std::size_t c = 0; c < content.cell_count(); ++c) {
    const int t = content.types[c];
    if (t == kVtkVertex || t == kVtkLine || t == kVtkTriangle || t == kVtkTetrahedron) continue;
    throw MeshFileError(file, "unsupported element type: VTK type " + std::to_string(t) + " (" + type_name(t) + ") of cell " +
                                  std::to_string(c) + "; only linear triangles and tetrahedra, with lines and vertices, are supported");
  }
  const auto has = [&](int type) { return std::find(content.types.begin(), content.types.end(), type) != content.types.end(); };
  if (has(kVtkTetrahedron)) return 3;
  if (has(kVtkTriangle)) return 2;
  throw MeshFileError(file, "empty mesh: no cells (tetrahedra or triangles)");
}

/// Why `values` cannot be the region tags of the cells of `type`; empty if they can.
std::string unusable_as_regions(const VtkContent& content, const std::vector<double>& values, int type) {
  if (values.size() != content.cell_count())
    return std::to_string(values.size()) + " values for " + std::to_string(content.cell_count()) + " cells";
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (content.types[c] != type) continue;
    const double v = values[c];
    if (!(v >= 1 && v <= INT32_MAX && std::floor(v) == v))
      return "cell " + std::to_string(c) + " has " + format_double(v) + " (a region tag is an integer from 1 to 2147483647)";
  }
  return {};
}

/// The region tag of every cell of `type` from the most preferred usable array; empty if none.
std::vector<int> region_tags(const VtkContent& content, int type, std::string_view cell_data, VtkMesh& out) {
  for (const auto name : kRegionArrayNames) {
    const auto it = content.region_arrays.find(name);
    if (it == content.region_arrays.end()) continue;
    if (const auto why = unusable_as_regions(content, it->second, type); !why.empty()) {
      if (out.regions_ignored.empty()) out.regions_ignored = std::string(cell_data) + " " + std::string(name) + " not used as regions: " + why;
      continue;
    }
    out.regions_from = name;
    out.regions_section = cell_data;
    std::vector<int> tags;
    for (std::size_t c = 0; c < content.cell_count(); ++c)
      if (content.types[c] == type) tags.push_back(static_cast<int>(it->second[c]));
    return tags;
  }
  return {};
}

}  // namespace

VtkMesh mesh_of_vtk_content(const VtkContent& content, const std::filesystem::path& file, std::string_view cell_data) {
  VtkMesh out;
  MeshData& mesh = out.mesh;
  mesh.dim = mesh_dimension(content, file);
  const int type = mesh.dim == 3 ? kVtkTetrahedron : kVtkTriangle;
  mesh.xyz.assign(content.xyz.begin(), content.xyz.end());
  for (std::size_t c = 0; c < content.cell_count(); ++c)
    if (content.types[c] == type)
      mesh.cells.insert(mesh.cells.end(), content.connectivity.begin() + content.offsets[c],
                        content.connectivity.begin() + content.offsets[c + 1]);
  std::vector<int> tags = region_tags(content, type, cell_data, out);
  if (tags.empty()) tags.assign(mesh.cells.size() / static_cast<std::size_t>(mesh.dim + 1), 1);
  for (const int t : tags) mesh.cell_class.push_back({mesh.dim, t});
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  for (const int t : tags) mesh.model.push_back({{mesh.dim, t}, "", {}});
  // Every vertex on the first region until the classification is inferred (read_mesh).
  mesh.vertex_class.assign(mesh.vertex_count(), {mesh.dim, tags.front()});
  return out;
}

VtkMesh read_vtk(std::string_view bytes, const std::filesystem::path& file) {
  return mesh_of_vtk_content(parse_vtk(bytes, file), file, "CELL_DATA");
}

}  // namespace meshswap::io::detail
