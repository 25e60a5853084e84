#pragma once
// The checks validate_mesh_data runs, one per group of invariants, in the order it runs them
// (internal to io/: the reader runs the cell checks before it infers a classification). Each
// assumes the ones before it passed and throws MeshFileError(file, reason).
#include <filesystem>

#include "io/mesh_data.hpp"

namespace meshswap::io {
struct ReadReport;
}

namespace meshswap::io::detail {

/// Every check and normalisation read_mesh gives what gmsh produced, in this order: shape,
/// vertex indices, coordinates, re-orientation of inverted cells, cells, facet sharing, the
/// inferred classification when no facet is listed, validate_mesh_data. Returns a MeshData
/// satisfying mesh_data.hpp or throws MeshFileError(file, reason).
MeshData checked_mesh_data(MeshData mesh, const std::filesystem::path& file, ReadReport* report);

/// dim, array sizes, at least one cell.
void check_shape(const MeshData& mesh, const std::filesystem::path& file);
/// Every vertex index of cells, facets and lower elements is < vertex_count().
void check_vertex_indices(const MeshData& mesh, const std::filesystem::path& file);
/// Finite coordinates; z = 0 in 2D.
void check_coordinates(const MeshData& mesh, const std::filesystem::path& file);
/// No flat cell, no inverted cell, no two cells on the same vertex set.
void check_cells(const MeshData& mesh, const std::filesystem::path& file);
/// No facet on more than two cells.
void check_facet_sharing(const MeshData& mesh, const std::filesystem::path& file);
/// Listed facets are faces of cells, listed once; every boundary/interface facet is listed.
void check_listed_facets(const MeshData& mesh, const std::filesystem::path& file);
/// Every ModelRef names a model entry of the right dimension; model entries are unique.
void check_classification(const MeshData& mesh, const std::filesystem::path& file);

}  // namespace meshswap::io::detail
