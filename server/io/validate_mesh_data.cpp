#include "io/validate_mesh_data.hpp"

#include "io/validate_steps.hpp"

namespace meshswap::io {

void detail::check_arrays(const MeshData& mesh, const std::filesystem::path& file) {
  check_shape(mesh, file);
  check_vertex_indices(mesh, file);
  check_coordinates(mesh, file);
}

void detail::check_cell_structure(const MeshData& mesh, const std::filesystem::path& file) {
  check_cells(mesh, file);
  check_facet_sharing(mesh, file);
}

void detail::check_facets_and_classification(const MeshData& mesh, const std::filesystem::path& file) {
  check_listed_facets(mesh, file);
  check_classification(mesh, file);
}

void validate_mesh_data(const MeshData& mesh, const std::filesystem::path& file_for_messages) {
  const auto& file = file_for_messages;
  detail::check_arrays(mesh, file);
  detail::check_cell_structure(mesh, file);
  detail::check_facets_and_classification(mesh, file);
}

}  // namespace meshswap::io
