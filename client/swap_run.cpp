#include "swap_run.hpp"

#include <chrono>
#include <stdexcept>

#include "cli_args.hpp"
#include "db/native_view_2d.hpp"
#include "swap2d/edge_swapper.hpp"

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

SwapRun run_swaps(db::MeshDb& mesh, const SwapPlan& plan, const ProgressReport& progress) {
  if (mesh.dim() != 2) throw std::invalid_argument("3D swapping is not built yet");
  SwapRun run;
  const auto start = std::chrono::steady_clock::now();
  for (swap::Criterion c : plan.criteria) {
    db::NativeView2D view(mesh, mesh.sets().root(), std::nullopt);
    swap::EdgeSwapper2D<db::NativeView2D> swapper(view, {c, plan.user}, plan.recursion);
    auto report = [&](const swap::SwapResult& so_far) {
      if (progress) progress(c, so_far.passes, so_far.swaps);
    };
    const swap::SwapResult r = swapper.swap_all(report);
    run.steps.push_back({c, r.passes, r.swaps});
    run.swaps += r.swaps;
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace meshswap::cli
