#include "io/validate_mesh_data.hpp"

#include "io/validate_steps.hpp"

namespace meshswap::io {

void detail::check_arrays(const MeshData& mesh, const std::filesystem::path& file) {
  check_shape(mesh, file);
  check_vertex_indices(mesh, file);
  check_coordinates(mesh, file);
}

std::size_t detail::check_cell_structure(const MeshData& mesh, const CellFacets& cell_facets,
                                         const std::filesystem::path& file) {
  check_cells(mesh, cell_facets, file);
  return check_facet_sharing(cell_facets, mesh.dim, file);
}

void detail::check_facets_and_classification(const MeshData& mesh, const CellFacets& cell_facets,
                                             const std::filesystem::path& file) {
  check_listed_facets(mesh, cell_facets, file);
  check_classification(mesh, file);
}

void detail::check_cells_and_facets(const MeshData& mesh, const std::filesystem::path& file) {
  const auto cell_facets = cell_facets_by_key(mesh);
  check_cell_structure(mesh, cell_facets, file);
  check_listed_facets(mesh, cell_facets, file);
}

void validate_mesh_data(const MeshData& mesh, const std::filesystem::path& file_for_messages) {
  const auto& file = file_for_messages;
  detail::check_arrays(mesh, file);
  detail::check_cells_and_facets(mesh, file);
  detail::check_classification(mesh, file);
}

}  // namespace meshswap::io
