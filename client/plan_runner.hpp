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

/// make_2d() / make_3d() return a view of the mesh; one view serves every step, so the block
/// pattern copies the mesh once.
template <typename Make2D, typename Make3D>
SwapRun run_plan(int dim, const SwapPlan& plan, Make2D make_2d, Make3D make_3d, const ProgressReport& progress) {
  SwapRun run;
  const auto start = std::chrono::steady_clock::now();
  const auto run_steps = [&](auto& view, auto step) {
    for (swap::Criterion c : plan.criteria) {
      const auto step_start = std::chrono::steady_clock::now();
      run.steps.push_back(step(view, plan, c, progress));
      run.steps.back().seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
    }
    finish(view);
  };
  if (dim == 2) {
    auto view = make_2d();
    run_steps(view, [](auto& v, const SwapPlan& p, swap::Criterion c, const ProgressReport& r) { return swap_step_2d(v, p, c, r); });
  } else {
    auto view = make_3d();
    run_steps(view, [](auto& v, const SwapPlan& p, swap::Criterion c, const ProgressReport& r) { return swap_step_3d(v, p, c, r); });
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace meshswap::cli
