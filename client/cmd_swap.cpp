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
                            [--no-edge-swap] [--boundary-mutable] [--max-edge-ring N]

Swaps the mesh IN until no swap improves it and writes the result to OUT. Vertices never
move; the boundary and the interfaces between model regions never change (in 3D, with
--boundary-mutable, coplanar boundary faces of one model face may be reconnected). 2D: edge
swaps. 3D: face swaps 2-3, 3-2, 2-2, 4-4 and edge swaps (N tets around an edge -> 2N-4).
Prints the quality before and after (min/max angle, dihedral in 3D, 10-degree bins).

  --criterion C[,C...]   delaunay (default), max-min-sine, min-max-angle; a list runs in order
  --no-recursion         plain passes over all edges until one swaps nothing, instead of
                         re-checking the four edges around each swap at once
  --no-edge-swap         3D: face swaps only
  --boundary-mutable     3D: allow 2-2 swaps of coplanar boundary faces on one model face
  --max-edge-ring N      3D: edge swaps of at most N tets around the edge (3..16, default 7)
  --report FILE.json     also write a JSON report: dim, cells_before, cells_after, swaps,
                         steps (criterion, passes, swaps, by_kind), swap_seconds, linkage,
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
  ParsedArgs args(argc, argv, 2, {{"criterion", true},
                                         {"no-recursion", false},
                                         {"no-edge-swap", false},
                                         {"boundary-mutable", false},
                                         {"max-edge-ring", true},
                                         {"report", true},
                                         {"help", false}});
  if (args.has("help")) {
    std::cout << kHelp;
    return kOk;
  }
  args.expect_positional(2, "IN and OUT (see meshswap swap --help)");
  const std::string in = args.positional()[0], out = args.positional()[1];
  SwapPlan plan;
  plan.criteria = parse_criteria(args.value("criterion").value_or("delaunay"));
  plan.recursion = !args.has("no-recursion");
  plan.edge_swapping = !args.has("no-edge-swap");
  plan.boundary_mutable = args.has("boundary-mutable");
  plan.max_edge_ring = static_cast<int>(args.number("max-edge-ring", 7, 3, 16));

  LoadedMesh loaded = load_mesh(in);
  std::cerr << describe_read_report(in, loaded.report);
  const MeshStats before = compute_stats(loaded.db);
  const SwapRun run = run_swaps(loaded.db, plan, terminal_progress());
  if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\r\033[K");  // clear the progress line
  const io::MeshData swapped = db::to_mesh_data(loaded.db);
  const MeshStats after = compute_stats(loaded.db, swapped);

  io::write_mesh(swapped, out);
  if (auto report = args.value("report")) write_swap_report(*report, before, after, run, "native");

  std::cout << in << " -> " << out << ": " << run.swaps() << " swaps";
  if (run.flips() != run.swaps()) std::cout << " (" << run.flips() << " as face flips)";
  std::cout << " in " << run.seconds << " s";
  for (const SwapStep& s : run.steps) {
    std::cout << "; " << swap::criterion_name(s.criterion) << " " << s.swaps << " in " << s.passes << " passes";
    for (const auto& [kind, n] : s.by_kind) std::cout << " " << kind << ":" << n;
    if (s.pass_limit_hit) std::cout << " (stopped at the pass limit)";
  }
  std::cout << "\n" << quality::format_quality_table(before.quality, &after.quality);
  return kOk;
}

}  // namespace meshswap::cli
