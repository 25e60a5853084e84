#pragma once
#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>

#include "io/mesh_data.hpp"

namespace meshswap::io {

/// Throws MeshFileError(file_for_messages, reason) on the first violated invariant of
/// mesh_data.hpp, checked in this order: sizes and dimension, vertex indices, finite
/// coordinates (and z = 0 in 2D), flat and inverted cells (exact orientation test), duplicate
/// cells, facets (each a face of a cell, listed once, none on more than two cells, every
/// boundary/interface facet listed), classification (every ModelRef names a model entry of the
/// right dimension). Numbers in messages are 0-based positions in `mesh`.
void validate_mesh_data(const MeshData& mesh, const std::filesystem::path& file_for_messages);

/// Finite coordinates (3 per vertex; z = 0 in 2D), within the range meshswap's measures take
/// (quality/coordinate_range.hpp); else MeshFileError(file, reason), naming a vertex by
/// vertex_name(its index). validate_mesh_data's check, for coordinates that come alone.
void check_coordinates(std::span<const double> xyz, int dim, const std::filesystem::path& file,
                       const std::function<std::string(std::size_t)>& vertex_name);

}  // namespace meshswap::io
