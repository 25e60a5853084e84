// meshswap swap IN OUT [--criterion C[,C...]] [--no-recursion] [--report FILE.json]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "db/convert.hpp"
#include "mesh_loading.hpp"
#include "mesh_stats.hpp"
#include "quality/table.hpp"
#include "swap_report.hpp"
#include "swap_run.hpp"

namespace meshswap::cli {
namespace {

constexpr const char* kHelp = R"(usage: meshswap swap IN OUT [--criterion C[,C...]] [--no-recursion] [--report FILE.json]

Swaps the mesh IN until no swap improves it and writes the result to OUT. Vertices never
move; boundary edges and edges between model regions never change. Prints the quality
before and after (min/max angle, counts in 10-degree bins).

  --criterion C[,C...]   delaunay (default), max-min-sine, min-max-angle; a list runs in order
  --no-recursion         plain passes over all edges until one swaps nothing, instead of
                         re-checking the four edges around each swap at once
  --report FILE.json     also write a JSON report: dim, cells_before, cells_after, swaps,
                         steps (criterion, passes, swaps), swap_seconds, linkage,
                         quality_before, quality_after

exit codes: 0 ok, 2 usage, 3 bad input
)";

/// Progress on stderr when it is a terminal and the run has lasted a second.
ProgressReport terminal_progress() {
  if (!isatty(STDERR_FILENO)) return {};
  const auto start = std::chrono::steady_clock::now();
  return [start](swap::Criterion c, std::size_t passes, std::size_t swaps) {
    if (std::chrono::steady_clock::now() - start < std::chrono::seconds(1)) return;
    std::fprintf(stderr, "\r%s: pass %zu, %zu swaps   ", swap::criterion_name(c), passes + 1, swaps);
  };
}

}  // namespace

int run_swap(int argc, char** argv) {
  ParsedArgs args(argc, argv, 2, {{"criterion", true}, {"no-recursion", false}, {"report", true}, {"help", false}});
  if (args.has("help")) {
    std::cout << kHelp;
    return kOk;
  }
  args.expect_positional(2, "IN and OUT (see meshswap swap --help)");
  const std::string in = args.positional()[0], out = args.positional()[1];
  SwapPlan plan;
  plan.criteria = parse_criteria(args.value("criterion").value_or("delaunay"));
  plan.recursion = !args.has("no-recursion");

  LoadedMesh loaded = load_mesh(in);
  std::cerr << describe_read_report(in, loaded.report);
  if (loaded.db.dim() != 2) throw io::MeshFileError(in, "a 3D mesh: this build swaps 2D meshes only");
  const MeshStats before = compute_stats(loaded.db);
  const SwapRun run = run_swaps(loaded.db, plan, terminal_progress());
  if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\r\033[K");  // clear the progress line
  const MeshStats after = compute_stats(loaded.db);

  io::write_mesh(db::to_mesh_data(loaded.db), out);
  if (auto report = args.value("report")) write_swap_report(*report, before, after, run, "native");

  std::cout << in << " -> " << out << ": " << run.swaps << " swaps in " << run.seconds << " s";
  for (const SwapStep& s : run.steps) {
    std::cout << "; " << swap::criterion_name(s.criterion) << " " << s.swaps << " in " << s.passes << " passes";
  }
  std::cout << "\n" << quality::format_quality_table(before.quality, &after.quality);
  return kOk;
}

}  // namespace meshswap::cli
