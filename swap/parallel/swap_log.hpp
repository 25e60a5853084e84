#pragma once
// SwapLog: swaps as they are to be made again on a mesh, in order. Swap k replaced the cells
// named old_ids[old_begin, old_begin + old_count) by new_cells[new_begin, new_begin +
// new_count) (soup vertices, positively oriented), with new boundary faces on new_boundary.
// The i-th new cell of the log is named first_new_id + i.
//
// In a patch's own log (tet_patch.hpp) a cell made by an earlier swap of the patch is named
// kMadeInPatch | its place among the patch's new cells, until the round gives it its name.
#include <array>
#include <cstdint>
#include <vector>

namespace meshswap::swap {

struct SwapLog {
  static constexpr std::uint64_t kMadeInPatch = std::uint64_t{1} << 63;

  struct Swap {
    std::uint32_t old_begin, old_count, new_begin, new_count;
    std::int32_t new_boundary;
  };
  std::vector<Swap> swaps;
  std::vector<std::uint64_t> old_ids;
  std::vector<std::array<std::uint32_t, 4>> new_cells;
  std::uint64_t first_new_id = 0;

  /// The name of a cell of a patch's log, the patch's new cells named from `base` on.
  static std::uint64_t named(std::uint64_t id, std::uint64_t base) {
    return id & kMadeInPatch ? base + (id & ~kMadeInPatch) : id;
  }

  /// A patch's log, its new cells named from `base` on.
  void name_from(std::uint64_t base) {
    for (std::uint64_t& id : old_ids) id = named(id, base);
    first_new_id = base;
  }
};

}  // namespace meshswap::swap
