#include "swap_run.hpp"

#include "cli_args.hpp"
#include "db/native_view_2d.hpp"
#include "db/native_view_3d.hpp"
#include "plan_runner.hpp"
#include "views/api_views.hpp"
#include "views/block_views.hpp"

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
  const auto root = mesh.sets().root();
  return run_plan(
      mesh.dim(), plan, [&] { return db::NativeView2D(mesh, root, std::nullopt); },
      [&] { return db::NativeView3D(mesh, root, std::nullopt); }, progress);
}

namespace {

SwapRun run_uncounted(views::ApiMesh api, views::CallPattern pattern, const SwapPlan& plan,
                      const ProgressReport& progress) {
  if (pattern == views::CallPattern::block) {
    return run_plan(
        api.mesh.getGeometricDimension(), plan, [&] { return views::BlockView2D(api); },
        [&] { return views::BlockView3D(api); }, progress);
  }
  return run_plan(
      api.mesh.getGeometricDimension(), plan, [&] { return views::ApiView2D(api); },
      [&] { return views::ApiView3D(api); }, progress);
}

void collect(std::string_view interface, std::span<const glue::CallStats> stats, std::vector<MethodCalls>& out) {
  for (const glue::CallStats& s : stats) {
    if (s.calls > 0) out.push_back({std::string(interface) + "." + std::string(s.name), s.calls, s.seconds});
  }
}

}  // namespace

SwapRun run_swaps(views::ApiMesh api, const ApiCalls& how, const SwapPlan& plan, const ProgressReport& progress) {
  if (!how.counted) return run_uncounted(api, how.pattern, plan, progress);
  idl::glue::MeshCounting mesh(api.mesh);
  idl::glue::ModelCounting model(api.model);
  idl::glue::RelationsCounting relations(api.relations);
  SwapRun run = run_uncounted(views::ApiMesh{mesh, model, relations}, how.pattern, plan, progress);
  collect("Mesh", mesh.stats(), run.calls);
  collect("Model", model.stats(), run.calls);
  collect("Relations", relations.stats(), run.calls);
  return run;
}

}  // namespace meshswap::cli
