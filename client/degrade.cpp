#include "degrade.hpp"

#include "quality/angles.hpp"
#include "swap_run.hpp"

namespace meshswap::cli {

double WorseningMeasure::calc_quality(std::span<const std::array<double, 3>> cell) const {
  return quality::triangle_min_sine(cell[0].data(), cell[1].data(), cell[2].data());
}

std::size_t degrade_2d(db::MeshDb& mesh) {
  const WorseningMeasure measure;
  SwapPlan plan;
  plan.criteria = {swap::Criterion::user};
  plan.user = &measure;
  return run_swaps(mesh, plan).swaps();
}

}  // namespace meshswap::cli
