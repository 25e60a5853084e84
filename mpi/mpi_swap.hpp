#pragma once
// meshswap-mpi swap on more than one rank (or on one, with parts): rank 0 reads IN, or every
// rank its parts of a partitioned IN (part_input.hpp), and every rank gets the rest of the
// mesh (its vertices and boundary) and cuts its cells loose as a soup (mesh_soup.hpp); the
// plan's criteria run one after the other by DistributedRounds (the first round moves the
// cells to their blocks' ranks); then rank 0 gathers the cells, checks the mesh and writes
// OUT, or (--split-output) every rank writes its part (part_output.hpp). A run that fails
// leaves no OUT and no part: each is a temporary file renamed into place.
#include <mpi.h>

#include <filesystem>
#include <optional>

#include "io/mesh_io.hpp"
#include "quality/summary.hpp"
#include "swap_run.hpp"

namespace meshswap::mpi {

struct MpiSwapJob {
  std::filesystem::path in, out;
  cli::SwapPlan plan;
  std::optional<io::OutputFormat> format;  // unset: as meshswap swap chooses
  quality::Statistics statistics = quality::Statistics::basic;
  std::optional<std::filesystem::path> report;
  bool progress = false;  // a line on stderr for each round (rank 0)
  bool split_output = false;  // OUT as the parts of a partitioned mesh, one a rank (part_output.hpp)
  /// False for meshswap-mpi split (no criteria): the mesh written as it was read.
  bool swaps() const { return !plan.criteria.empty(); }
};

/// Runs the job on every rank of `comm` (collective); rank 0 prints what meshswap swap prints.
/// Returns the exit code. An error rank 0 finds before the swap (a bad IN, an OUT it cannot
/// write) is said once by rank 0, and every rank returns its code; an error later throws.
int run_mpi_swap(MPI_Comm comm, const MpiSwapJob& job);

}  // namespace meshswap::mpi
