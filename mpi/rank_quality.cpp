#include "rank_quality.hpp"

#include <algorithm>
#include <cmath>

#include "mpi_comm.hpp"

namespace meshswap::mpi {
namespace {

quality::QualitySummary combined(const quality::QualitySummary& mine, MPI_Comm comm) {
  quality::QualitySummary all = mine;
  std::vector<std::uint64_t> counts{mine.cells};
  counts.insert(counts.end(), mine.angle_bins.begin(), mine.angle_bins.end());
  counts.insert(counts.end(), mine.cells_min_below.begin(), mine.cells_min_below.end());
  counts.insert(counts.end(), mine.cells_max_above.begin(), mine.cells_max_above.end());
  all_reduce(counts, MPI_SUM, comm);
  std::size_t at = 0;
  all.cells = counts[at++];
  for (auto& b : all.angle_bins) b = counts[at++];
  for (auto& c : all.cells_min_below) c = counts[at++];
  for (auto& c : all.cells_max_above) c = counts[at++];
  const bool has = mine.cells > 0;  // a rank without cells has no extremes
  all.min_angle_deg = all_reduce<double>(has ? mine.min_angle_deg : HUGE_VAL, MPI_MIN, comm);
  all.max_angle_deg = all_reduce<double>(has ? mine.max_angle_deg : -HUGE_VAL, MPI_MAX, comm);
  const double sum_min_sine = all_reduce<double>(mine.mean_min_sine * static_cast<double>(mine.cells), MPI_SUM, comm);
  all.mean_min_sine = all.cells ? sum_min_sine / static_cast<double>(all.cells) : 0.0;
  all.non_delaunay_facets.reset();
  return all;
}

}  // namespace

quality::QualitySummary quality_over_ranks(MPI_Comm comm, std::span<const double> xyz, const swap::TetSoup& part,
                                           quality::Statistics statistics) {
  std::vector<std::uint32_t> cells;
  cells.reserve(4 * part.cell_count());
  for (const auto& c : part.cells) cells.insert(cells.end(), c.begin(), c.end());
  const std::int32_t holders = all_reduce<std::int32_t>(part.cell_count() > 0, MPI_SUM, comm);
  quality::QualitySummary mine =
      quality::summarize_quality(3, xyz, cells, holders <= 1 ? statistics : quality::Statistics::basic);
  if (holders > 1) return combined(mine, comm);
  const std::int32_t holder = all_reduce<std::int32_t>(part.cell_count() > 0 ? rank_of(comm) : 0, MPI_MAX, comm);
  broadcast_bytes(&mine, sizeof mine, holder, comm);
  return mine;
}

void all_reduce_box(swap::PatchBox& box, MPI_Comm comm) {
  std::vector<double> lo(box.lo.begin(), box.lo.end()), hi(box.hi.begin(), box.hi.end());
  all_reduce(lo, MPI_MIN, comm);
  all_reduce(hi, MPI_MAX, comm);
  std::copy(lo.begin(), lo.end(), box.lo.begin());
  std::copy(hi.begin(), hi.end(), box.hi.begin());
}

}  // namespace meshswap::mpi
