// meshswap stats FILE [--json]
#include <iostream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "mesh_loading.hpp"
#include "mesh_stats.hpp"

namespace meshswap::cli {
namespace {

constexpr const char* kStatsHelp = R"(usage: meshswap stats FILE [--json]

Prints a mesh's counts (per dimension and per region) and its quality: 2D triangle angles or
3D dihedral angles (min, max, counts in 10-degree bins), the mean per-cell minimum sine, and
the number of interior facets that are not locally Delaunay.

  FILE     .msh (2.2/4.1, ASCII/binary), .vtk (legacy) or .mesh (Medit)
  --json   print one JSON object instead of the table
           (keys include dim, vertices, facets, cells, regions, min_angle, max_angle
            [degrees], angle_bins, cells_min_below_10, cells_max_above_160, mean_min_sine,
            non_delaunay_facets)

exit codes: 0 ok, 2 usage, 3 bad input file
)";

}  // namespace

int run_stats(int argc, char** argv) {
  ParsedArgs args(argc, argv, 2, {{"json", false}, {"help", false}});
  if (args.has("help")) {
    std::cout << kStatsHelp;
    return kOk;
  }
  args.expect_positional(1, "FILE (see meshswap stats --help)");
  const std::string file = args.positional()[0];
  LoadedMesh loaded = load_mesh(file);
  std::cerr << describe_read_report(file, loaded.report);
  const MeshStats stats = compute_stats(loaded.db);
  std::cout << (args.has("json") ? stats_json(file, stats, loaded.report) : stats_text(file, stats));
  return kOk;
}

}  // namespace meshswap::cli
