#pragma once
// The steps of a SwapPlan over any pair of views (one per dimension): each criterion runs
// swap_all in turn on one view, and the run is timed from the view's making to the last
// change sent (so a view's set-up — the block pattern's copy — counts as swapping time).
#include <chrono>

#include "swap2d/edge_swapper.hpp"
#include "swap3d/swapper3d.hpp"
#include "swap_run.hpp"

namespace meshswap::cli {

template <typename View>
SwapStep swap_step_2d(View& view, const SwapPlan& plan, swap::Criterion c, const ProgressReport& progress) {
  swap::EdgeSwapper2D<View> swapper(view, {c, plan.user}, plan.recursion);
  const swap::SwapResult r = swapper.swap_all([&](const swap::SwapResult& so_far) {
    if (progress) progress(c, so_far.passes, so_far.swaps);
  });
  return {c, r.passes, r.swaps, r.swaps, {}, false};
}

template <typename View>
SwapStep swap_step_3d(View& view, const SwapPlan& plan, swap::Criterion c, const ProgressReport& progress) {
  swap::Swap3DSettings settings;
  settings.choice = {c, plan.user};
  settings.recursion = plan.recursion;
  settings.edge_swapping = plan.edge_swapping;
  settings.boundary_mutable = plan.boundary_mutable;
  settings.max_edge_ring = plan.max_edge_ring;
  if (plan.faces_per_block) {
    settings.faces_per_block = *plan.faces_per_block;
    settings.blocked_from_faces = 0;
  }
  swap::Swapper3D<View> swapper(view, settings);
  const swap::Swap3DResult r = swapper.swap_all([&](const swap::Swap3DResult& so_far) {
    if (progress) progress(c, so_far.passes, so_far.swaps);
  });
  return {c, r.passes, r.swaps, r.flips, r.by_kind, r.pass_limit_hit};
}

/// A view that queues its changes sends them before the step ends.
template <typename View>
void finish(View& view) {
  if constexpr (requires { view.finish(); }) view.finish();
}

/// Each criterion of the plan in turn on one view (so the block pattern copies the mesh
/// once), then the view's last changes sent; the run timed from the view's making.
template <int Dim, typename Make>
SwapRun run_plan_in(const SwapPlan& plan, Make make, const ProgressReport& progress) {
  SwapRun run;
  const auto start = std::chrono::steady_clock::now();
  auto view = make();
  for (swap::Criterion c : plan.criteria) {
    const auto step_start = std::chrono::steady_clock::now();
    if constexpr (Dim == 2) {
      run.steps.push_back(swap_step_2d(view, plan, c, progress));
    } else {
      run.steps.push_back(swap_step_3d(view, plan, c, progress));
    }
    run.steps.back().seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
  }
  finish(view);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

/// make_2d() / make_3d() return a view of the mesh, of its dimension.
template <typename Make2D, typename Make3D>
SwapRun run_plan(int dim, const SwapPlan& plan, Make2D make_2d, Make3D make_3d, const ProgressReport& progress) {
  return dim == 2 ? run_plan_in<2>(plan, make_2d, progress) : run_plan_in<3>(plan, make_3d, progress);
}

}  // namespace meshswap::cli
