#include "distributed_rounds.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <sstream>
#include <string>

#include "mpi_comm.hpp"
#include "zoltan_parts.hpp"

namespace meshswap::mpi {

namespace {

constexpr int kRoot = 0;
constexpr int kIdBits = 40;  // every rank names its new cells of a round in its own 2^40 ids

// The element at place `at` of the rising order of every rank's values (finite, >= 0): the
// least x with more than `at` values <= x, found by halving the range of x's bits (a
// non-negative float's bits order as it does).
float value_at(const std::vector<float>& mine, std::uint64_t at, MPI_Comm comm) {
  std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(HUGE_VALF);
  while (lo < hi) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    const float x = std::bit_cast<float>(mid);
    std::uint64_t count = 0;
    for (float v : mine) count += v <= x;
    if (all_reduce(count, MPI_SUM, comm) > at) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return std::bit_cast<float>(lo);
}

// The centre of block b of a cut into n blocks a side moved by `quarters` (patch_cut.hpp).
std::array<double, 3> block_centre(const swap::PatchBox& box, std::uint32_t n, int quarters, std::size_t b) {
  const std::uint32_t slabs = quarters == 0 ? n : n + 1;
  const std::size_t slab[3] = {b % slabs, b / slabs % slabs, b / slabs / slabs};
  std::array<double, 3> centre{};
  for (int a = 0; a < 3; ++a) {
    const double h = (box.hi[a] - box.lo[a]) / n;
    centre[a] = box.lo[a] + (static_cast<double>(slab[a]) + 0.5 - quarters / 4.0) * h;
  }
  return centre;
}

// Each block's members by rising id: what a block holds does not depend on where its cells
// came from, nor its order on the order they arrived in.
void sort_blocks_by_id(swap::PatchCut& cut, const swap::TetSoup& part) {
  for (std::size_t b = 0; b < cut.count(); ++b) {
    auto first = cut.members.begin() + static_cast<std::ptrdiff_t>(cut.blocks[b]);
    auto last = cut.members.begin() + static_cast<std::ptrdiff_t>(cut.blocks[b + 1]);
    std::sort(first, last, [&](std::uint32_t x, std::uint32_t y) { return part.ids[x] < part.ids[y]; });
  }
}

std::string kinds_text(const std::map<std::string, std::size_t>& by_kind) {
  std::ostringstream text;
  for (const auto& [kind, n] : by_kind) text << kind << ' ' << n << '\n';
  return text.str();
}

}  // namespace

DistributedRounds::DistributedRounds(MPI_Comm comm, swap::TetSoup& part, const swap::PatchBox& box,
                                     const swap::PatchSettings& patches)
    : comm_(comm), rank_(rank_of(comm)), ranks_(size_of(comm)), part_(part), box_(box), patches_(patches) {
  spare_.coords = part_.coords;
  spare_.model_dims = part_.model_dims;
}

std::uint32_t DistributedRounds::blocks_per_axis() {
  const std::uint64_t cells = all_reduce<std::uint64_t>(part_.cell_count(), MPI_SUM, comm_);
  const std::uint32_t n = swap::patch_blocks_per_axis(cells, patches_.cells_per_patch);
  if (n <= 1 || !patches_.fit_to_cells) return n;
  const float p99 = value_at(swap::cell_extents(part_, box_), cells * 99 / 100, comm_);
  return std::min(n, swap::blocks_for_extent(p99));
}

// cells_in_play (patch_cut.hpp) over the whole soup: a vertex is next to an unsettled one on
// some rank's cell, so the marks are OR-ed over the ranks before the cells are counted. The
// whole rounds keep `reached` as the threaded rounds do (every rank the same).
std::vector<std::uint8_t> DistributedRounds::in_play(const std::vector<std::uint8_t>& unsettled,
                                                     std::vector<std::uint8_t>* reached) const {
  if (unsettled.empty()) return {};
  std::vector<std::uint8_t> near = swap::near_unsettled(part_, unsettled);
  all_reduce(near, MPI_MAX, comm_);
  swap::keep_reached(near, reached);
  return swap::cells_near(part_, near);
}

// The rank of each block: rank 0 for the one block of a whole round, else HSFC over the
// blocks weighted by their cells in play on all ranks.
std::vector<int> DistributedRounds::owners_of(const swap::PatchCut& cut, std::uint32_t n, int quarters) const {
  if (cut.count() == 1) return {kRoot};
  std::vector<double> weights(cut.count());
  for (std::size_t b = 0; b < cut.count(); ++b) weights[b] = static_cast<double>(cut.of(b).size());
  all_reduce(weights, MPI_SUM, comm_);
  std::vector<std::array<double, 3>> centres(cut.count());
  for (std::size_t b = 0; b < cut.count(); ++b) centres[b] = block_centre(box_, n, quarters, b);
  return block_owners(comm_, centres, weights);
}

std::vector<std::uint8_t> DistributedRounds::round(std::uint32_t n, int quarters,
                                                   const std::vector<std::uint8_t>& unsettled,
                                                   const swap::Swap3DSettings& settings, swap::Swap3DResult& total,
                                                   std::uint64_t& in_play_cells, std::vector<std::uint8_t>* reached) {
  // Where each cell of the round goes: its block's rank, if in play; else it stays.
  const std::vector<std::uint8_t> play = in_play(unsettled, reached);
  const swap::PatchCut cut = swap::cut_soup(part_, box_, n, quarters, play);
  in_play_cells = all_reduce<std::uint64_t>(cut.members.size(), MPI_SUM, comm_);
  const std::vector<int> owners = owners_of(cut, n, quarters);
  std::vector<int> destination(part_.cell_count(), rank_);
  for (std::size_t b = 0; b < cut.count(); ++b) {
    for (std::uint32_t c : cut.of(b)) destination[c] = owners[b];
  }
  std::vector<std::uint8_t> play_after;  // empty: all in play, as before
  if (!play.empty()) {
    for (std::size_t c = 0; c < part_.cell_count(); ++c) {
      if (destination[c] == rank_) play_after.push_back(play[c]);
    }
  }
  migrate_cells(comm_, part_, destination);
  if (!play.empty()) play_after.resize(part_.cell_count(), 1);  // the arrivals: all in play

  // This rank's blocks, swapped as patches.
  swap::PatchCut mine = swap::cut_soup(part_, box_, n, quarters, play_after);
  sort_blocks_by_id(mine, part_);
  std::uint64_t next_id = (std::uint64_t{1} + rounds_ * static_cast<std::uint64_t>(ranks_) +
                           static_cast<std::uint64_t>(rank_)) << kIdBits;
  const std::uint64_t first_id = next_id;
  std::vector<std::uint8_t> again =
      swap::PatchRounds::swap_round(part_, mine, unsettled, settings, std::max(patches_.threads, 1u), spare_, next_id,
                                    {}, total);
  if (next_id - first_id >= (std::uint64_t{1} << kIdBits)) throw MpiError("a round made more than 2^40 cells on one rank");
  std::swap(part_, spare_);

  // The vertices to try again, on every rank.
  if (all_reduce<std::uint32_t>(again.empty() ? 0 : 1, MPI_MAX, comm_) == 0) return {};
  if (again.empty()) again.assign(part_.coords.size(), 0);
  all_reduce(again, MPI_MAX, comm_);
  return again;
}

swap::Swap3DResult DistributedRounds::swap_all(const swap::Swap3DSettings& settings,
                                               const std::function<void(const RoundFacts&)>& progress) {
  swap::Swap3DResult mine;
  const std::uint32_t n = blocks_per_axis();
  std::vector<std::uint8_t> unsettled;  // empty: every face in scope (the first round)
  std::vector<std::uint8_t> reached;    // the whole rounds' vertices near an unsettled one, so far
  std::size_t passes = 0;
  bool deadline_hit = false;
  for (std::size_t r = 0;; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const bool whole = n == 1 || r >= patches_.max_cut_rounds;
    std::uint64_t in_play_cells = 0;
    unsettled = whole ? round(1, 0, unsettled, settings, mine, in_play_cells, &reached)
                      : round(n, swap::cut_quarters(r), unsettled, settings, mine, in_play_cells, nullptr);
    ++passes;
    ++rounds_;
    if (progress) {
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress({r, whole, in_play_cells, all_reduce<std::uint64_t>(mine.swaps, MPI_SUM, comm_), seconds});
    }
    if (unsettled.empty()) break;
    const bool late = settings.deadline && std::chrono::steady_clock::now() >= *settings.deadline;
    if (all_reduce<std::uint32_t>(late ? 1 : 0, MPI_MAX, comm_) != 0) {
      deadline_hit = true;  // the soup is whole between rounds
      break;
    }
  }
  swap::Swap3DResult total = sum_over_ranks(mine, comm_);
  total.passes = passes;
  total.deadline_hit = total.deadline_hit || deadline_hit;
  return total;
}

swap::Swap3DResult sum_over_ranks(const swap::Swap3DResult& mine, MPI_Comm comm) {
  swap::Swap3DResult total;
  total.swaps = all_reduce<std::uint64_t>(mine.swaps, MPI_SUM, comm);
  total.flips = all_reduce<std::uint64_t>(mine.flips, MPI_SUM, comm);
  total.pass_limit_hit = all_reduce<std::uint32_t>(mine.pass_limit_hit, MPI_MAX, comm) != 0;
  total.deadline_hit = all_reduce<std::uint32_t>(mine.deadline_hit, MPI_MAX, comm) != 0;
  const std::string text = kinds_text(mine.by_kind);
  std::vector<char> all = gather_to(std::vector<char>(text.begin(), text.end()), kRoot, comm);
  broadcast(all, kRoot, comm);
  std::istringstream lines(std::string(all.begin(), all.end()));
  std::string kind;
  std::size_t count = 0;
  while (lines >> kind >> count) total.by_kind[kind] += count;
  return total;
}

}  // namespace meshswap::mpi
