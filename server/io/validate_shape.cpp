// check_shape, check_vertex_indices, check_coordinates (and their range).
#include <algorithm>
#include <cmath>
#include <string>

#include "io/mesh_file_error.hpp"
#include "io/text_format.hpp"
#include "io/validate_mesh_data.hpp"
#include "io/validate_steps.hpp"
#include "quality/coordinate_range.hpp"

namespace meshswap::io::detail {
namespace {

void require(bool ok, const std::filesystem::path& file, const std::string& reason) {
  if (!ok) throw MeshFileError(file, reason);
}

std::string count_mismatch(const char* what, std::size_t have, std::size_t want) {
  return std::string(what) + " has " + std::to_string(have) + " entries, expected " +
         std::to_string(want);
}

void check_lower_shape(const LowerElements& lower, int dim, const std::filesystem::path& file) {
  require(lower.dim == 0 || (lower.dim == 1 && dim == 3), file,
          "lower elements of dimension " + std::to_string(lower.dim) +
              " in a " + std::to_string(dim) + "D mesh (only points, and lines in 3D)");
  const auto per = static_cast<std::size_t>(lower.dim + 1);
  require(lower.vertices.size() % per == 0, file, "lower element vertex list is not a multiple of " + std::to_string(per));
  require(lower.classes.size() == lower.vertices.size() / per, file,
          count_mismatch("lower element classification", lower.classes.size(), lower.vertices.size() / per));
}

void check_indices(const std::vector<std::uint32_t>& list, std::size_t per, const char* what,
                   std::size_t vertex_count, const std::filesystem::path& file) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i] < vertex_count) continue;
    throw MeshFileError(file, std::string(what) + " " + std::to_string(i / per) + " names vertex " +
                                  std::to_string(list[i]) + ", but there are only " +
                                  std::to_string(vertex_count) + " vertices");
  }
}

/// The bounding box's longest side.
double extent(std::span<const double> xyz) {
  double low[3] = {xyz[0], xyz[1], xyz[2]}, high[3] = {xyz[0], xyz[1], xyz[2]};
  for (std::size_t i = 3; i < xyz.size(); ++i) {
    low[i % 3] = std::min(low[i % 3], xyz[i]);
    high[i % 3] = std::max(high[i % 3], xyz[i]);
  }
  return std::max({high[0] - low[0], high[1] - low[1], high[2] - low[2]});
}

std::string range_advice() {
  return "meshswap takes meshes within " + format_double(quality::kLargestCoordinate) + " of the origin and at least " +
         format_double(quality::kSmallestExtent) + " across (beyond, its angles and sines overflow or underflow); "
         "scale the mesh into that range";
}

}  // namespace

void check_shape(const MeshData& mesh, const std::filesystem::path& file) {
  require(mesh.dim == 2 || mesh.dim == 3, file, "mesh dimension is " + std::to_string(mesh.dim) + ", expected 2 or 3");
  require(mesh.xyz.size() % 3 == 0, file, "coordinate list is not a multiple of 3");
  require(mesh.vertex_class.size() == mesh.vertex_count(), file,
          count_mismatch("vertex classification", mesh.vertex_class.size(), mesh.vertex_count()));
  const auto per_cell = static_cast<std::size_t>(mesh.dim + 1);
  require(mesh.cells.size() % per_cell == 0, file, "cell vertex list is not a multiple of " + std::to_string(per_cell));
  require(mesh.cell_count() > 0, file, "empty mesh: no cells (tetrahedra or triangles)");
  require(mesh.cell_count() <= kMaxCells, file,
          std::to_string(mesh.cell_count()) + " cells: meshswap takes at most " + std::to_string(kMaxCells));
  require(mesh.cell_class.size() == mesh.cell_count(), file,
          count_mismatch("cell classification", mesh.cell_class.size(), mesh.cell_count()));
  const auto per_facet = static_cast<std::size_t>(mesh.dim);
  require(mesh.facets.size() % per_facet == 0, file, "facet vertex list is not a multiple of " + std::to_string(per_facet));
  require(mesh.facet_class.size() == mesh.facet_count(), file,
          count_mismatch("facet classification", mesh.facet_class.size(), mesh.facet_count()));
  for (const auto& lower : mesh.lower) check_lower_shape(lower, mesh.dim, file);
}

void check_vertex_indices(const MeshData& mesh, const std::filesystem::path& file) {
  const std::size_t n = mesh.vertex_count();
  check_indices(mesh.cells, static_cast<std::size_t>(mesh.dim + 1), "cell", n, file);
  check_indices(mesh.facets, static_cast<std::size_t>(mesh.dim), "facet", n, file);
  for (const auto& lower : mesh.lower)
    check_indices(lower.vertices, static_cast<std::size_t>(lower.dim + 1),
                  lower.dim == 0 ? "point element" : "line element", n, file);
}

void check_coordinates(const MeshData& mesh, const std::filesystem::path& file) {
  io::check_coordinates(mesh.xyz, mesh.dim, file, [](std::size_t v) { return "vertex " + std::to_string(v); });
}

}  // namespace meshswap::io::detail

namespace meshswap::io {

using detail::format_double;

void check_coordinates(std::span<const double> xyz, int dim, const std::filesystem::path& file,
                       const std::function<std::string(std::size_t)>& vertex_name) {
  double largest = 0;
  for (std::size_t v = 0; v < xyz.size() / 3; ++v) {
    const double* p = &xyz[3 * v];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw MeshFileError(file, vertex_name(v) + " has a non-finite coordinate (" + format_double(p[0]) + ", " +
                                    format_double(p[1]) + ", " + format_double(p[2]) + ")");
    if (dim == 2 && p[2] != 0.0)
      throw MeshFileError(file, "2D meshes must lie in the plane z = 0 (" + vertex_name(v) + " has z = " + format_double(p[2]) + ")");
    largest = std::max({largest, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  }
  if (largest > quality::kLargestCoordinate)
    throw MeshFileError(file, "a coordinate reaches " + format_double(largest) + " in magnitude: " + detail::range_advice());
  if (const double across = xyz.empty() ? 0.0 : detail::extent(xyz); across > 0 && across < quality::kSmallestExtent)
    throw MeshFileError(file, "the mesh is " + format_double(across) + " across: " + detail::range_advice());
}

}  // namespace meshswap::io
