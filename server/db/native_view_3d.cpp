#include "db/native_view_3d.hpp"

namespace meshswap::db {

std::vector<NativeView3D::Cell> NativeView3D::replace_cells(std::span<const Cell> old_cells,
                                                            std::span<const std::array<Vertex, 4>> new_cells,
                                                            Model new_boundary) {
  std::vector<std::array<std::uint32_t, 4>> slots;
  for (const auto& c : new_cells) slots.push_back({c[0].index(), c[1].index(), c[2].index(), c[3].index()});
  return replace_cavity(old_cells, slots, new_boundary);
}

}  // namespace meshswap::db
