#pragma once
// Reading a partitioned mesh (io/msh_parts.hpp: NAME_1.msh ... NAME_N.msh, as gmsh splits
// one) on the ranks: rank r reads parts r + 1, r + 1 + P, ...; rank 0 gathers their nodes,
// facets and lower elements (the boundary: small beside the cells), numbers the vertices by
// rising node tag and the facets and lower elements by rising element tag — the numbers a
// single file of the same mesh gets (io/mesh_io.hpp) — and every rank then holds that rest of
// the mesh and its own parts' cells, named by their element tags. So a mesh gives the same
// swap whether it is read from one file or from its parts.
//
// What a single file's read checks and these cannot see part by part is checked over the
// ranks (face_check.hpp): every boundary and interface face listed, no face on three cells,
// no two cells on one side of a face, every listed facet a face of some cell.
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::mpi {

/// What a rank holds once a mesh is read: the rest (every rank) and its cells.
struct RankMesh {
  io::MeshData rest;                  ///< without cells: io::MeshData's invariants otherwise
  std::vector<std::uint32_t> cells;   ///< 4 vertices each (rest's numbers), positively oriented
  std::vector<io::ModelRef> classes;  ///< one region per cell
  std::vector<std::uint64_t> ids;     ///< one per cell: its element tag (below 2^40)
  std::size_t parts = 0;              ///< the partitioned mesh's part count
  std::size_t reoriented = 0;         ///< inverted cells flipped, over every rank
};

/// True if `in` names a partitioned mesh: `in` itself is not there and its first part is.
bool names_partitioned_mesh(const std::filesystem::path& in);

/// Reads the partitioned mesh saved as `whole` into `mesh` (collective). Returns the exit code
/// every rank agrees on; on an error the lowest rank that found one has said why (naming
/// the part file, or `whole` for what only the whole mesh shows).
int read_partitioned_mesh(MPI_Comm comm, const std::filesystem::path& whole, RankMesh& mesh);

}  // namespace meshswap::mpi
