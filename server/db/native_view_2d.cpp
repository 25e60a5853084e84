#include "db/native_view_2d.hpp"

namespace meshswap::db {

std::vector<NativeView2D::Cell> NativeView2D::replace_cells(std::span<const Cell> old_cells,
                                                            std::span<const std::array<Vertex, 3>> new_cells) {
  std::vector<std::array<std::uint32_t, 4>> slots;
  for (const auto& c : new_cells) slots.push_back({c[0].index(), c[1].index(), c[2].index(), MeshDb::kNone});
  return replace_cavity(old_cells, slots, kUnclassified);
}

}  // namespace meshswap::db
