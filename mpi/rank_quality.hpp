#pragma once
// The quality summary (quality/summary.hpp) of cells spread over the ranks.
#include <mpi.h>

#include "io/mesh_data.hpp"
#include "parallel/patch_cut.hpp"
#include "parallel/tet_soup.hpp"
#include "quality/summary.hpp"

namespace meshswap::mpi {

/// On every rank (collective): where one rank holds every cell, that rank's summary as it is
/// (a single file's figures, bit for bit, `statistics` as asked); else the ranks' combined:
/// counts and bins added, extremes taken, the mean of the minimum sines weighted by cells,
/// and no count of non-Delaunay facets (it needs the whole mesh). `xyz`: every vertex's.
quality::QualitySummary quality_over_ranks(MPI_Comm comm, std::span<const double> xyz, const swap::TetSoup& part,
                                           quality::Statistics statistics);

/// The box of every rank's box, on every rank.
void all_reduce_box(swap::PatchBox& box, MPI_Comm comm);

}  // namespace meshswap::mpi
