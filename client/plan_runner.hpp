#pragma once
// The steps of a SwapPlan over any pair of views (one per dimension): each criterion runs
// swap_all in turn on one view, and the run is timed from the view's making to the last
// change sent (so a view's set-up — the block pattern's copy — counts as swapping time).
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include "swap2d/edge_swapper.hpp"
#include "parallel/view_patches.hpp"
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

/// When a run started at `start` must stop (plan.time_limit_seconds), if it must.
using Deadline = std::optional<std::chrono::steady_clock::time_point>;
inline Deadline deadline_of(const SwapPlan& plan, std::chrono::steady_clock::time_point start) {
  if (!plan.time_limit_seconds) return std::nullopt;
  return start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(*plan.time_limit_seconds));
}

inline swap::Swap3DSettings settings_3d(const SwapPlan& plan, swap::Criterion c, Deadline deadline = std::nullopt) {
  swap::Swap3DSettings settings;
  settings.choice = {c, plan.user};
  settings.recursion = plan.recursion;
  settings.edge_swapping = plan.edge_swapping;
  settings.boundary_mutable = plan.boundary_mutable;
  settings.max_edge_ring = plan.max_edge_ring;
  settings.attack_worst = plan.attack_worst;
  if (plan.only_worse_than_deg) settings.only_below_sine = std::sin(*plan.only_worse_than_deg * std::numbers::pi / 180.0);
  settings.deadline = deadline;
  if (plan.faces_per_block) {
    settings.faces_per_block = *plan.faces_per_block;
    settings.blocked_from_faces = 0;
  }
  return settings;
}

inline swap::PatchSettings patch_settings(const SwapPlan& plan) {
  swap::PatchSettings patches;
  patches.threads = plan.threads;
  if (plan.cells_per_patch) {  // as asked, whatever the cells' lengths
    patches.cells_per_patch = *plan.cells_per_patch;
    patches.fit_to_cells = false;
  }
  return patches;
}

inline SwapStep step_of(swap::Criterion c, const swap::Swap3DResult& r) {
  return {c, r.passes, r.swaps, r.flips, r.by_kind, r.pass_limit_hit, r.deadline_hit};
}

/// Whether the run's last step stopped at the plan's deadline: the steps after it are not run.
inline bool stopped_at_deadline(const SwapRun& run) { return !run.steps.empty() && run.steps.back().deadline_hit; }

/// Each criterion of the plan in turn, step(c) swapping it, each step timed, until one stops
/// at the plan's deadline (the steps after it are not run).
template <typename Step>
void run_steps(const SwapPlan& plan, SwapRun& run, Step step) {
  for (swap::Criterion c : plan.criteria) {
    if (stopped_at_deadline(run)) break;
    const auto step_start = std::chrono::steady_clock::now();
    run.steps.push_back(step(c));
    run.steps.back().seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
  }
}

template <typename View>
SwapStep swap_step_3d(View& view, const SwapPlan& plan, swap::Criterion c, Deadline deadline,
                      const ProgressReport& progress) {
  swap::Swapper3D<View> swapper(view, settings_3d(plan, c, deadline));
  return step_of(c, swapper.swap_all([&](const swap::Swap3DResult& so_far) {
    if (progress) progress(c, so_far.passes, so_far.swaps);
  }));
}

/// The plan's 3D criteria with threads (plan.threads > 0): by rounds of patches
/// (swap/parallel/), the view's mesh read into a soup, each patch's swaps made on the view as
/// the rounds go. A criterion the mesh is not cut for (fewer cells than about two patches, or
/// cells too long for them: PatchRounds::cuts) runs on the view itself, with the serial
/// kernel, and the mesh is read again for the next one.
template <typename View>
void run_in_patches(View& view, const SwapPlan& plan, Deadline deadline, const ProgressReport& progress, SwapRun& run) {
  const swap::PatchSettings patches = patch_settings(plan);
  std::optional<swap::ViewSoup<View>> soup;
  std::optional<swap::PatchRounds> rounds;
  run_steps(plan, run, [&](swap::Criterion c) {
    if (!soup) {
      auto cells = swap::ViewSoup<View>::cells_of(view, view.faces_in_scope());
      if (swap::cuts_into_patches(cells.size(), patches)) {
        soup.emplace(view, std::move(cells));
        rounds.emplace(soup->soup(), patches);
      }
    }
    if (rounds && rounds->cuts()) {
      return step_of(c, rounds->swap_all(
                            settings_3d(plan, c, deadline), [&](const swap::SwapLog& log) { soup->make(log); },
                            [&](const swap::Swap3DResult& so_far) {
                              if (progress) progress(c, so_far.passes, so_far.swaps);
                            }));
    }
    rounds.reset();
    soup.reset();
    return swap_step_3d(view, plan, c, deadline, progress);
  });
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
  const Deadline deadline = deadline_of(plan, start);
  auto view = make();
  if constexpr (Dim == 3) {
    if (plan.threads > 0) {
      run_in_patches(view, plan, deadline, progress, run);
      finish(view);
      run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return run;
    }
  }
  run_steps(plan, run, [&](swap::Criterion c) {
    if constexpr (Dim == 2) {
      return swap_step_2d(view, plan, c, progress);
    } else {
      return swap_step_3d(view, plan, c, deadline, progress);
    }
  });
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
