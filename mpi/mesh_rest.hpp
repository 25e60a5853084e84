#pragma once
// The rest of a mesh: a tetrahedral MeshData without its cells (vertices and their classes,
// the listed facets, the lower elements, the model and its groups), which every rank holds
// when the cells are spread over the ranks.
#include <mpi.h>

#include "io/mesh_data.hpp"

namespace meshswap::mpi {

/// Root's mesh, but for its cells, on every rank (others' cells are left as they are).
/// Collective.
void broadcast_mesh_rest(io::MeshData& mesh, int root, MPI_Comm comm);

}  // namespace meshswap::mpi
