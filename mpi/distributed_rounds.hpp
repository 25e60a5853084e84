#pragma once
// The parallel swap's rounds of patches (swap/parallel/patch_rounds.hpp) over ranks: each rank
// holds a part of the soup; a round cuts the whole soup's box into the same blocks as on one
// machine, Zoltan's HSFC gives each block with cells in play to a rank, the cells move there
// (Zoltan_Migrate), and each rank swaps its blocks as patches, on its threads, by the same
// code as the threaded swap. The seams move from round to round as they do there; after
// max_cut_rounds the cells still in play go to rank 0, as one patch. The rounds end when no
// rank has a face to try again: every face, the parts' interfaces and the boundary included,
// was tried inside a patch after its last change and failed.
//
//   round r:  rank 0: blocks 0 3 4 | rank 1: blocks 1 2 5   (HSFC over the blocks in play)
//             -> cells in play to their block's rank; the others stay where they are
//             -> each rank: PatchRounds::swap_round over its own blocks
//             -> the vertices to try again: OR over the ranks, on every rank
//
// What a block holds, and so what its patch makes, depends on the whole soup alone: the cells
// in play, their blocks and the unsettled vertices are the same as one machine's rounds would
// find, whichever rank holds them. So the output cells are the same for any number of ranks,
// and the same as `meshswap swap --threads N` with the same patches.
//
// Every rank holds every vertex's coordinates (24 bytes a vertex, ~4 a tet) and a byte a
// vertex for the unsettled ones; the cells are split.
#include <mpi.h>

#include <cstdint>
#include <functional>
#include <optional>

#include "parallel/patch_rounds.hpp"

namespace meshswap::mpi {

/// What one round did, for a progress line (on every rank).
struct RoundFacts {
  std::size_t round = 0;       // of this swap_all, from 0
  bool whole = false;          // the cells in play as one patch, on rank 0
  std::uint64_t in_play = 0;   // cells, over the ranks
  std::uint64_t swaps = 0;     // so far in this swap_all, over the ranks
  double seconds = 0;          // the round's
};

class DistributedRounds {
 public:
  /// `part`: this rank's cells (named by ids unique over the ranks, below 2^40), swapped in
  /// place; `box`: the whole soup's (patch_cut.hpp's box_of), the same on every rank.
  DistributedRounds(MPI_Comm comm, swap::TetSoup& part, const swap::PatchBox& box, const swap::PatchSettings& patches);

  /// One criterion over the whole soup; the result is the sum over the ranks (on every rank),
  /// passes the rounds. Collective.
  swap::Swap3DResult swap_all(const swap::Swap3DSettings& settings,
                              const std::function<void(const RoundFacts&)>& progress = {});

  /// The rounds run so far, by every swap_all.
  std::size_t rounds() const { return rounds_; }

 private:
  std::uint32_t blocks_per_axis();
  std::vector<std::uint8_t> in_play(const std::vector<std::uint8_t>& unsettled, std::vector<std::uint8_t>* reached) const;
  std::vector<std::uint8_t> round(std::uint32_t n, int quarters, const std::vector<std::uint8_t>& unsettled,
                                  const swap::Swap3DSettings& settings, swap::Swap3DResult& total,
                                  std::uint64_t& in_play_cells, std::vector<std::uint8_t>* reached);
  std::vector<int> owners_of(const swap::PatchCut& cut, std::uint32_t n, int quarters) const;

  MPI_Comm comm_;
  int rank_, ranks_;
  swap::TetSoup& part_;
  swap::TetSoup spare_;
  swap::PatchBox box_;
  swap::PatchSettings patches_;
  std::size_t rounds_ = 0;
};

/// The sum of every rank's result, on every rank (passes are swap_all's: its rounds).
swap::Swap3DResult sum_over_ranks(const swap::Swap3DResult& mine, MPI_Comm comm);

}  // namespace meshswap::mpi
