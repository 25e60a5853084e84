#include "io/validate_mesh_data.hpp"

#include "io/validate_steps.hpp"

namespace meshswap::io {

void validate_mesh_data(const MeshData& mesh, const std::filesystem::path& file_for_messages) {
  const auto& file = file_for_messages;
  detail::check_shape(mesh, file);
  detail::check_vertex_indices(mesh, file);
  detail::check_coordinates(mesh, file);
  detail::check_cells(mesh, file);
  detail::check_facet_sharing(mesh, file);
  detail::check_listed_facets(mesh, file);
  detail::check_classification(mesh, file);
}

}  // namespace meshswap::io
