#include "degrade.hpp"

#include "db/native_view_2d.hpp"
#include "quality/angles.hpp"
#include "swap2d/edge_swapper.hpp"

namespace meshswap::cli {

double WorseningMeasure::calc_quality(std::span<const std::array<double, 3>> cell) const {
  return quality::triangle_min_sine(cell[0].data(), cell[1].data(), cell[2].data());
}

std::size_t degrade_2d(db::MeshDb& mesh) {
  const WorseningMeasure measure;
  db::NativeView2D view(mesh, mesh.sets().root(), std::nullopt);
  swap::EdgeSwapper2D<db::NativeView2D> swapper(view, {swap::Criterion::user, &measure}, true);
  return swapper.swap_all().swaps;
}

}  // namespace meshswap::cli
