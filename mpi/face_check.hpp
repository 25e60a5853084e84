#pragma once
// check_faces: what a single file's read checks of a mesh's faces (io/validate_steps.hpp),
// over cells spread across the ranks. Each rank first matches its own cells' faces; a face on
// one of its cells (a boundary, or a seam between ranks) or a listed one goes to the rank its
// vertices hash to, which so sees every cell on it; a face on two of its cells, unlisted, is
// settled where it is (16 bytes a face while they are matched, 32 a face sent):
//   on 1 cell      a boundary facet: it must be listed
//   on 2 cells     on its two sides (else the cells overlap: duplicates, or a fold); listed
//                  if their regions differ (an interface)
//   on 3 or more   an error: at most two cells share a face
// and every listed facet must be a face of some cell.
#include <mpi.h>

#include <filesystem>
#include <vector>

#include "parallel/tet_soup.hpp"

namespace meshswap::mpi {

/// Checks the faces of every rank's `part` against the facets `listed` (3 vertices each, the
/// same on every rank). Collective; returns the exit code every rank agrees on, the lowest
/// rank that found a fault having said it (MeshFileError naming `label`; cells are named by
/// their ids, vertices by their numbers).
int check_faces(MPI_Comm comm, const std::filesystem::path& label, const swap::TetSoup& part,
                const std::vector<std::uint32_t>& listed);

}  // namespace meshswap::mpi
