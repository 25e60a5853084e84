// meshswap stats FILE [--json]
#include <iostream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "io/mesh_io.hpp"
#include "mesh_loading.hpp"
#include "mesh_stats.hpp"
#include "terminal_steps.hpp"

namespace meshswap::cli {
namespace {

constexpr const char* kStatsHelp = R"(usage: meshswap stats FILE [--json] [--stats basic|full]

Prints a mesh's counts (per dimension and per region) and its quality: 2D triangle angles or
3D dihedral angles (min, max, counts in 10-degree bins) and the mean per-cell minimum sine;
with --stats full, also the number of interior facets that are not locally Delaunay.

  FILE          .msh (2.2/4.1, ASCII/binary), .vtk (legacy), .vtu (VTK XML) or .mesh (Medit)
  --json        print one JSON object instead of the table
                (keys include dim, vertices, facets, cells, regions, min_angle, max_angle
                 [degrees], angle_bins, cells_min_below_10, cells_max_above_160,
                 mean_min_sine, and with --stats full non_delaunay_facets)
  --stats S     basic (default): the angles, one pass over the cells; full: also the
                non-Delaunay facets (every facet matched with its neighbour and tested:
                about as long again)

exit codes: 0 ok, 2 usage, 3 bad input file
)";

}  // namespace

int run_stats(int argc, char** argv) {
  ParsedArgs args(argc, argv, 2, {{"json", false}, {"stats", true}, {"help", false}});
  if (args.has("help")) {
    std::cout << kStatsHelp;
    return kOk;
  }
  args.expect_positional(1, "FILE (see meshswap stats --help)");
  const std::string file = args.positional()[0];
  const quality::Statistics statistics = statistics_option(args);
  show_step("reading and measuring " + file);
  io::ReadReport report;
  quality::QualitySummary quality;  // measured while the read checks the facets
  const auto measure = [&](const io::MeshData& m) { quality = quality::summarize_quality(m.dim, m.xyz, m.cells, statistics); };
  const io::MeshData mesh = io::read_mesh(file, &report, {.beside_checks = measure});  // no database: the figures need none
  clear_step();
  std::cerr << describe_read_report(file, report);
  const MeshStats stats = compute_stats(mesh, report.faces, quality);
  std::cout << (args.has("json") ? stats_json(file, stats, report) : stats_text(file, stats));
  return kOk;
}

}  // namespace meshswap::cli
