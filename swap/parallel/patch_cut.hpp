#pragma once
// How a round of the parallel swap (patch_rounds.hpp) cuts its soup into patches: the cells in
// play this round, by block of the box, each block's in the soup's order.
//
//   round 0: cut at 0      round 1: at h/2      round 2: at h/4      round 3: at 3h/4 ...
//   |    |    |    |       |  |    |    |  |    | |    |    |   |    |   |    |    | |
//
// The cuts move every round, so that a face on a seam of one round lies inside a patch of
// another: a face near a cut of one axis in one round is near no cut of that axis in the next
// three.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "parallel/tet_soup.hpp"

namespace meshswap::swap {

/// The cells a round works on, by block: blocks[b] .. blocks[b + 1] in members; the others,
/// left as they are, in rest (both in the soup's order).
struct PatchCut {
  std::vector<std::uint32_t> members;
  std::vector<std::size_t> blocks;
  std::vector<std::uint32_t> rest;
  std::size_t count() const { return blocks.size() - 1; }
  std::span<const std::uint32_t> of(std::size_t b) const {
    return std::span(members).subspan(blocks[b], blocks[b + 1] - blocks[b]);
  }
};

/// The box of the soup's vertices (a swap moves none).
struct PatchBox {
  std::array<double, 3> lo, hi;
};
PatchBox box_of(const TetSoup& soup);

/// Blocks along each axis for a soup of `cells` cells, blocks of about cells_per_patch
/// (0: one block).
std::uint32_t patch_blocks_per_axis(std::size_t cells, std::size_t cells_per_patch);

/// The most blocks along each axis of the soup's box for which a block is at least
/// kBlockPerCell times as long as 99% of the soup's cells, on every axis (1 at the least). Where cells are long (a split
/// cube's first cells span it), a seam lies beside most of them and would hold back nearly
/// every swap for another round: such a soup is better swapped as one patch.
inline constexpr double kBlockPerCell = 10;
std::uint32_t blocks_cells_fit(const TetSoup& soup, const PatchBox& box);
/// blocks_cells_fit's two halves, for a soup held in parts: each cell's longest extent along
/// an axis, as a part of the box's side along it; and the blocks for the 99th percentile of
/// the whole soup's extents (the element at place size * 99 / 100 in rising order).
std::vector<float> cell_extents(const TetSoup& soup, const PatchBox& box);
std::uint32_t blocks_for_extent(float p99);

/// The cells in play in a round whose faces with an `unsettled` vertex (by soup vertex) are
/// to be tried, or every cell where `unsettled` is empty: those with two vertices next to an
/// unsettled one (or unsettled). A try of face f reads f's cells and the cells around f's
/// edges; f's vertices are next to its unsettled one, and each of those cells holds two of
/// them. By cell; empty: all.
///
/// `reached`, where given (by soup vertex; empty at first), is OR-ed with this round's
/// vertices next to an unsettled one and counts as theirs. The whole rounds keep it from round
/// to round, so that their cells in play only grow: a try that reads past them (the attack on
/// a bad tet reads cells two and more away from its faces) finds them grown the next time,
/// until it reads no seam, and the rounds end.
std::vector<std::uint8_t> cells_in_play(const TetSoup& soup, std::span<const std::uint8_t> unsettled,
                                        std::vector<std::uint8_t>* reached = nullptr);
/// The vertices next to an unsettled one (or unsettled), OR-ed with *reached and kept there
/// where it is given: cells_in_play's first half.
std::vector<std::uint8_t> near_unsettled(const TetSoup& soup, std::span<const std::uint8_t> unsettled,
                                         std::vector<std::uint8_t>* reached = nullptr);
/// ORs *reached into `near` and keeps the result there (reached empty at first: all 0), where
/// reached is given: how near_unsettled keeps its marks.
void keep_reached(std::vector<std::uint8_t>& near, std::vector<std::uint8_t>* reached);
/// The cells with two vertices `near`: cells_in_play's second half.
std::vector<std::uint8_t> cells_near(const TetSoup& soup, std::span<const std::uint8_t> near);

/// The box cut into n blocks a side, the cuts moved by `quarters` quarters of a block (0 .. 3;
/// n = 1, 0 quarters: one block, the whole box); each cell in play (all, where in_play is
/// empty) goes to the block of its centroid.
PatchCut cut_soup(const TetSoup& soup, const PatchBox& box, std::uint32_t n, int quarters,
                  std::span<const std::uint8_t> in_play);

/// The quarters of round r's cuts.
int cut_quarters(std::size_t round);

}  // namespace meshswap::swap
