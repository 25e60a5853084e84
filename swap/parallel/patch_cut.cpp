#include "parallel/patch_cut.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace meshswap::swap {

std::uint32_t patch_blocks_per_axis(std::size_t cells, std::size_t cells_per_patch) {
  if (cells_per_patch == 0) return 1;
  const double n = std::round(std::cbrt(static_cast<double>(cells) / static_cast<double>(cells_per_patch)));
  return static_cast<std::uint32_t>(std::clamp(n, 1.0, 256.0));
}

std::vector<float> cell_extents(const TetSoup& soup, const PatchBox& box) {
  std::array<double, 3> side{};
  for (int a = 0; a < 3; ++a) side[a] = box.hi[a] - box.lo[a];
  std::vector<float> extent(soup.cell_count());
  for (std::size_t c = 0; c < soup.cell_count(); ++c) {
    double most = 0;
    for (int a = 0; a < 3; ++a) {
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (std::uint32_t v : soup.cells[c]) {
        lo = std::min(lo, soup.coords[v][a]);
        hi = std::max(hi, soup.coords[v][a]);
      }
      if (side[a] > 0) most = std::max(most, (hi - lo) / side[a]);
    }
    extent[c] = static_cast<float>(most);
  }
  return extent;
}

std::uint32_t blocks_for_extent(float p99) {
  if (!(p99 > 0)) return 1;
  return static_cast<std::uint32_t>(std::clamp(1.0 / (kBlockPerCell * p99), 1.0, 256.0));
}

std::uint32_t blocks_cells_fit(const TetSoup& soup, const PatchBox& box) {
  if (soup.cell_count() == 0) return 1;
  std::vector<float> extent = cell_extents(soup, box);
  const auto p99 = extent.begin() + static_cast<std::ptrdiff_t>(extent.size() * 99 / 100);
  std::nth_element(extent.begin(), p99, extent.end());
  return blocks_for_extent(*p99);
}

int cut_quarters(std::size_t round) {
  constexpr int kQuarters[4] = {0, 2, 1, 3};
  return kQuarters[round % 4];
}

std::vector<std::uint8_t> near_unsettled(const TetSoup& soup, std::span<const std::uint8_t> unsettled,
                                         std::vector<std::uint8_t>* reached) {
  std::vector<std::uint8_t> near(unsettled.begin(), unsettled.end());
  for (const auto& cell : soup.cells) {
    if (unsettled[cell[0]] | unsettled[cell[1]] | unsettled[cell[2]] | unsettled[cell[3]]) {
      for (std::uint32_t v : cell) near[v] = 1;
    }
  }
  keep_reached(near, reached);
  return near;
}

void keep_reached(std::vector<std::uint8_t>& near, std::vector<std::uint8_t>* reached) {
  if (!reached) return;
  if (reached->empty()) reached->assign(near.size(), 0);
  for (std::size_t v = 0; v < near.size(); ++v) near[v] |= (*reached)[v];
  *reached = near;
}

std::vector<std::uint8_t> cells_near(const TetSoup& soup, std::span<const std::uint8_t> near) {
  std::vector<std::uint8_t> in_play(soup.cell_count());
  for (std::size_t c = 0; c < soup.cell_count(); ++c) {
    const auto& cell = soup.cells[c];
    in_play[c] = near[cell[0]] + near[cell[1]] + near[cell[2]] + near[cell[3]] >= 2;
  }
  return in_play;
}

std::vector<std::uint8_t> cells_in_play(const TetSoup& soup, std::span<const std::uint8_t> unsettled,
                                        std::vector<std::uint8_t>* reached) {
  if (unsettled.empty()) return {};
  return cells_near(soup, near_unsettled(soup, unsettled, reached));
}

PatchBox box_of(const TetSoup& soup) {
  PatchBox box;
  box.lo.fill(HUGE_VAL);
  box.hi.fill(-HUGE_VAL);
  for (const auto& cell : soup.cells) {
    for (std::uint32_t v : cell) {
      for (int a = 0; a < 3; ++a) {
        box.lo[a] = std::min(box.lo[a], soup.coords[v][a]);
        box.hi[a] = std::max(box.hi[a], soup.coords[v][a]);
      }
    }
  }
  return box;
}

// Blocks of side h = box / n; with a shift of q quarters, the cuts lie at lo + (k - q/4) h,
// so n + 1 slabs per axis.
PatchCut cut_soup(const TetSoup& soup, const PatchBox& box, std::uint32_t n, int quarters,
                  std::span<const std::uint8_t> in_play) {
  const std::uint32_t slabs = quarters == 0 ? n : n + 1;
  std::array<double, 3> scale{};
  for (int a = 0; a < 3; ++a) scale[a] = box.hi[a] > box.lo[a] ? n / (box.hi[a] - box.lo[a]) : 0;
  const double shift = quarters / 4.0;
  auto slab = [&](int a, double x) {
    const double t = (x - box.lo[a]) * scale[a] + shift;
    if (!(t >= 1)) return std::uint32_t{0};
    return t >= slabs ? slabs - 1 : static_cast<std::uint32_t>(t);
  };
  constexpr std::uint32_t kLeft = ~std::uint32_t{0};
  std::vector<std::uint32_t> block_of(soup.cell_count());
  PatchCut cut;
  cut.blocks.assign(std::size_t{slabs} * slabs * slabs + 1, 0);
  for (std::size_t c = 0; c < soup.cell_count(); ++c) {
    if (!in_play.empty() && !in_play[c]) {
      block_of[c] = kLeft;
      cut.rest.push_back(static_cast<std::uint32_t>(c));
      continue;
    }
    std::array<double, 3> centroid{};
    for (std::uint32_t v : soup.cells[c]) {
      for (int a = 0; a < 3; ++a) centroid[a] += soup.coords[v][a] / 4;
    }
    block_of[c] = slab(0, centroid[0]) + slabs * (slab(1, centroid[1]) + slabs * slab(2, centroid[2]));
    ++cut.blocks[block_of[c] + 1];
  }
  for (std::size_t b = 1; b < cut.blocks.size(); ++b) cut.blocks[b] += cut.blocks[b - 1];
  cut.members.resize(cut.blocks.back());
  std::vector<std::size_t> next(cut.blocks.begin(), cut.blocks.end() - 1);
  for (std::size_t c = 0; c < soup.cell_count(); ++c) {
    if (block_of[c] != kLeft) cut.members[next[block_of[c]]++] = static_cast<std::uint32_t>(c);
  }
  return cut;
}

}  // namespace meshswap::swap
