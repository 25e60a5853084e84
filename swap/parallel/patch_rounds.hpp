#pragma once
// The 3D swap on every core, by rounds of patches. Each round cuts the soup's box into blocks
// (patch_cut.hpp), a block's cells into one TetPatch, and swaps every patch at once with the
// serial kernel (Swapper3D), each on a thread's own copy; the patches' cells then make the
// next round's soup, in the blocks' order.
//
// A patch leaves its seam faces alone; the next round cuts the box elsewhere, so that they lie
// inside a patch there. After the first round only the faces that want another try are in
// scope (TetPatch::emit_unsettled: a try read a seam, or a swap made a cell on one), and only
// the cells they read are in play. The rounds end when none is left; after max_cut_rounds,
// each round takes every cell in play as one patch (no cuts: its only seams are where the
// cells in play end, which a round reaches past when a try read one). Then every face was
// tried inside a patch, after its last change, and failed: what the serial kernel ends with.
//
// Deterministic: how the soup is cut depends on its cells and coordinates alone, a patch's
// swaps on its cells alone (the kernel's order is the vertices' input order), and the next
// soup is put together, and the swaps handed on, in the blocks' order. So the output cells,
// and the order of every swap made on the mesh, are the same for any number of threads.
//
// Threads: std::jthread, one fewer helper than `threads`, the calling thread the last. The
// work is coarse (a patch of ~32,768 cells each) and its order fixed: nothing a task
// scheduler adds would be used. The caller's thread hands each patch's swaps on, in order, as
// soon as the patches before it are done, and swaps patches itself when none is ready.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "parallel/patch_cut.hpp"
#include "parallel/swap_log.hpp"
#include "parallel/tet_soup.hpp"
#include "swap3d/swapper3d.hpp"

namespace meshswap::swap {

struct PatchSettings {
  unsigned threads = 1;
  /// The box is cut into blocks of about this many cells (0: one patch, the whole soup).
  std::size_t cells_per_patch = std::size_t{1} << 15;
  std::size_t max_cut_rounds = 8;
  /// Fewer blocks where the soup's cells are long (patch_cut.hpp, blocks_cells_fit), else
  /// cells_per_patch alone.
  bool fit_to_cells = true;
};

/// Told each patch's swaps, in the order a mesh is to make them (the blocks' order, each
/// patch's as it made them), on the thread that called swap_all. The patches of one round
/// share no cell, so each swap can be made on the mesh as it is after the ones before.
using PatchSwaps = std::function<void(const SwapLog&)>;

/// Whether a soup of this many cells is cut into more than one patch.
bool cuts_into_patches(std::size_t cells, const PatchSettings& patches);

class PatchRounds {
 public:
  /// Swaps `soup` in place, criterion after criterion: a first soup, its cells named 0, 1,
  /// 2 ... (tet_soup.hpp); the new cells are named on from there.
  PatchRounds(TetSoup& soup, const PatchSettings& patches);

  /// Whether the soup, as it is, is cut into more than one patch (else swap_all swaps it
  /// whole, as one patch).
  bool cuts() { return blocks_per_axis() > 1; }

  /// One criterion's swap_all over the soup; the result so far goes to `progress` after
  /// each round. passes counts rounds.
  Swap3DResult swap_all(const Swap3DSettings& settings, const PatchSwaps& made,
                        const std::function<void(const Swap3DResult&)>& progress = {});

  /// One round over `soup` as `cut` cuts it (its blocks' cells in play, the rest left alone):
  /// every block swapped as a patch on `threads` threads, the faces with an `unsettled` vertex
  /// in scope (all where it is empty). The next soup goes to `next`: the cells left alone,
  /// then each block's; the cells made are named from next_id on, and the swaps go to `made`
  /// in the blocks' order. Returns the vertices to try again (by soup vertex; empty: none).
  /// swap_all's rounds, and a distributed swap's on each rank's part.
  static std::vector<std::uint8_t> swap_round(const TetSoup& soup, const PatchCut& cut,
                                              std::span<const std::uint8_t> unsettled,
                                              const Swap3DSettings& settings, unsigned threads, TetSoup& next,
                                              std::uint64_t& next_id, const PatchSwaps& made, Swap3DResult& total);

 private:
  struct Outcome;
  class Round;

  /// The soup's blocks along each axis, found once for the soup as it is (every swap_all
  /// changes it).
  std::uint32_t blocks_per_axis();

  TetSoup& soup_;
  PatchBox box_;
  TetSoup spare_;  // the next round's soup, its memory kept between rounds
  std::uint64_t next_id_;
  std::optional<std::uint32_t> blocks_;
  PatchSettings patches_;
};

}  // namespace meshswap::swap
