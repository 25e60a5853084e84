#include "swap_run.hpp"

#include <chrono>

#include "cli_args.hpp"
#include "db/native_view_2d.hpp"
#include "db/native_view_3d.hpp"
#include "swap2d/edge_swapper.hpp"
#include "swap3d/swapper3d.hpp"

namespace meshswap::cli {

std::vector<swap::Criterion> parse_criteria(const std::string& list) {
  std::vector<swap::Criterion> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    const auto c = swap::parse_criterion(name);
    if (!c || *c == swap::Criterion::user) {
      throw UsageError("unknown criterion '" + name + "' (delaunay, max-min-sine, min-max-angle)");
    }
    out.push_back(*c);
    start = comma + 1;
  }
  return out;
}

namespace {

SwapStep swap_2d(db::MeshDb& mesh, const SwapPlan& plan, swap::Criterion c, const ProgressReport& progress) {
  db::NativeView2D view(mesh, mesh.sets().root(), std::nullopt);
  swap::EdgeSwapper2D<db::NativeView2D> swapper(view, {c, plan.user}, plan.recursion);
  const swap::SwapResult r = swapper.swap_all([&](const swap::SwapResult& so_far) {
    if (progress) progress(c, so_far.passes, so_far.swaps);
  });
  return {c, r.passes, r.swaps, r.swaps, {}, false};
}

SwapStep swap_3d(db::MeshDb& mesh, const SwapPlan& plan, swap::Criterion c, const ProgressReport& progress) {
  db::NativeView3D view(mesh, mesh.sets().root(), std::nullopt);
  swap::Swap3DSettings settings;
  settings.choice = {c, plan.user};
  settings.recursion = plan.recursion;
  settings.edge_swapping = plan.edge_swapping;
  settings.boundary_mutable = plan.boundary_mutable;
  settings.max_edge_ring = plan.max_edge_ring;
  swap::Swapper3D<db::NativeView3D> swapper(view, settings);
  const swap::Swap3DResult r = swapper.swap_all([&](const swap::Swap3DResult& so_far) {
    if (progress) progress(c, so_far.passes, so_far.swaps);
  });
  return {c, r.passes, r.swaps, r.flips, r.by_kind, r.pass_limit_hit};
}

}  // namespace

SwapRun run_swaps(db::MeshDb& mesh, const SwapPlan& plan, const ProgressReport& progress) {
  SwapRun run;
  const auto start = std::chrono::steady_clock::now();
  for (swap::Criterion c : plan.criteria) {
    run.steps.push_back(mesh.dim() == 2 ? swap_2d(mesh, plan, c, progress) : swap_3d(mesh, plan, c, progress));
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace meshswap::cli
