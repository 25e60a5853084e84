#pragma once
// Writing the swapped mesh as a partitioned mesh (io/msh_parts.hpp): rank r writes its own
// cells as part r + 1 of P, NAME_{r+1}.msh, with nothing gathered on one rank but the facets.
//
//   cells          the rank's, in the rising order of their vertex tuples
//   facets         every face of a model face, once: rank 0 gathers the ranks' (the boundary
//                  and interfaces, small beside the cells), keeps the listed ones in their
//                  order and orientation and the new ones by vertices, each on the lowest
//                  rank that has a cell on it (outward from that cell where new)
//   lower          each point and line on the lowest rank whose cells hold its vertices
//   vertices       those of the part's cells (rank 0: and any vertex on no cell), tagged by
//                  their number + 1 as a single file tags them
//   element tags   cells of part 1, 2, ... (a run each; a mesh not swapped: its cells' own
//                  tags), then the facets in the order above, then the points, then the lines
// The parts are written beside their targets under temporary names and renamed into place
// only once every rank has written its own.
#include <mpi.h>

#include <filesystem>
#include <optional>
#include <vector>

#include "io/mesh_data.hpp"
#include "parallel/tet_soup.hpp"

namespace meshswap::mpi {

/// The facets of the soup spread over the ranks (every face on a model face, once), as
/// above, on every rank: 3 vertices each, their classes and the rank that writes each.
struct SoupFacets {
  std::vector<std::uint32_t> vertices;
  std::vector<io::ModelRef> classes;
  std::vector<std::int32_t> owner;
};

/// Collective.
SoupFacets facets_of_soup(MPI_Comm comm, const io::MeshData& rest, const swap::TetSoup& part,
                          const std::vector<io::ModelRef>& models);

/// Writes every rank's `part` as its part of the partitioned mesh saved as `whole`, `facets`
/// being facets_of_soup's (collective). `tags_from_ids`: a mesh not swapped (meshswap-mpi
/// split) keeps its cells' element tags, id + *tags_from_ids each (its cells in the order of
/// their ids), so that its parts swap as the file did. Returns the exit code every rank agrees
/// on (an error: no part renamed into place).
int write_partitioned_mesh(MPI_Comm comm, const std::filesystem::path& whole, const io::MeshData& rest,
                           const swap::TetSoup& part, const std::vector<io::ModelRef>& models, const SoupFacets& facets,
                           std::optional<std::uint64_t> tags_from_ids = std::nullopt);

}  // namespace meshswap::mpi
