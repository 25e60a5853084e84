#pragma once
// The checks validate_mesh_data runs, one per group of invariants, in the order it runs them
// (internal to io/: the reader runs the cell checks before it infers a classification). Each
// assumes the ones before it passed and throws MeshFileError(file, reason).
#include <filesystem>
#include <vector>

#include "io/cell_facets.hpp"
#include "io/mesh_data.hpp"
#include "io/mesh_io.hpp"  // ReadReport, ReadHooks

namespace meshswap::io::detail {

/// Every check and normalisation read_mesh gives what gmsh produced, in this order:
/// check_arrays, re-orientation of inverted cells, check_cell_structure, with `merge_copies`
/// (Medit files) merge_facet_copies (facet_copies.hpp), the inferred classification when no
/// facet is listed, check_arrays again, and check_facets_and_classification: all of
/// validate_mesh_data, each cell check once.
/// Returns a MeshData satisfying mesh_data.hpp or throws MeshFileError(file, reason); does
/// what `hooks` asks (mesh_io.hpp's ReadHooks).
MeshData checked_mesh_data(MeshData mesh, const std::filesystem::path& file, ReadReport* report,
                           bool merge_copies = false, const ReadHooks& hooks = {});

/// validate_mesh_data is these three, in this order.
/// check_shape, check_vertex_indices, check_coordinates.
void check_arrays(const MeshData& mesh, const std::filesystem::path& file);
/// check_cells, check_facet_sharing: they read the cells and vertices alone. The facet
/// checks take cell_facets_by_key(mesh), made once for both (it sorts every cell facet).
/// Returns the number of distinct facets of the cells, which the sharing check counts.
std::size_t check_cell_structure(const MeshData& mesh, const CellFacets& cell_facets,
                                 const std::filesystem::path& file);
/// check_listed_facets, check_classification.
void check_facets_and_classification(const MeshData& mesh, const CellFacets& cell_facets,
                                     const std::filesystem::path& file);
/// check_cell_structure and check_listed_facets on a sort of the cell facets made for them:
/// validate_mesh_data between check_arrays and check_classification, which alone the writers
/// rely on to read in bounds (write_mesh runs this beside the writer).
void check_cells_and_facets(const MeshData& mesh, const std::filesystem::path& file);

/// dim, array sizes, at least one cell.
void check_shape(const MeshData& mesh, const std::filesystem::path& file);
/// Every vertex index of cells, facets and lower elements is < vertex_count().
void check_vertex_indices(const MeshData& mesh, const std::filesystem::path& file);
/// Finite coordinates; z = 0 in 2D; within the range quality/coordinate_range.hpp gives.
void check_coordinates(const MeshData& mesh, const std::filesystem::path& file);
/// No flat cell, no inverted cell, no two cells on the same vertex set (found among the
/// cells of one facet in cell_facets_by_key(mesh)).
void check_cells(const MeshData& mesh, const CellFacets& cell_facets, const std::filesystem::path& file);
/// No facet on more than two cells; returns the number of distinct facets.
std::size_t check_facet_sharing(const CellFacets& cell_facets, int dim, const std::filesystem::path& file);
/// Listed facets are faces of cells, listed once; every boundary/interface facet is listed.
void check_listed_facets(const MeshData& mesh, const CellFacets& cell_facets,
                         const std::filesystem::path& file);
/// Every ModelRef names a model entry of the right dimension; model entries are unique.
void check_classification(const MeshData& mesh, const std::filesystem::path& file);

}  // namespace meshswap::io::detail
