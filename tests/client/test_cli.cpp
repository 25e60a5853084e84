#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include "cells_and_facets.hpp"
#include "io/mesh_io.hpp"
#include "run_cli.hpp"

namespace meshswap::testing {
namespace {

/// The number after "key": in a JSON text (the CLI's own pretty-printed output).
double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex re("\"" + key + "\": (-?[0-9.eE+-]+)");
  if (!std::regex_search(json, m, re)) {
    ADD_FAILURE() << "no key " << key << " in " << json;
    return 0;
  }
  return std::stod(m[1]);
}

TEST(Cli, NoArgumentsIsAUsageError) {
  const CliResult r = run_cli("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("usage"), std::string::npos);
}

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* cmd : {"--help", "stats --help", "generate --help"}) {
    const CliResult r = run_cli(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("usage: meshswap"), std::string::npos) << cmd;
  }
}

TEST(Cli, UnknownCommandOrOptionIsAUsageError) {
  EXPECT_EQ(run_cli("frobnicate").exit_code, 2);
  const CliResult r = run_cli("stats --bogus x.msh");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bogus"), std::string::npos);
  EXPECT_EQ(run_cli("generate pyramid out.msh").exit_code, 2);
  EXPECT_EQ(run_cli("generate random-cube out.msh --points many").exit_code, 2);
  EXPECT_EQ(run_cli("stats").exit_code, 2);
}

TEST(Cli, MissingFileIsBadInputNamingTheFile) {
  const CliResult r = run_cli("stats /nonexistent/nowhere.msh");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("/nonexistent/nowhere.msh"), std::string::npos) << r.err;
}

TEST(Cli, GenerateThenStatsRandomCube) {
  TempDir dir;
  const auto file = dir / "cube.msh";
  const CliResult g = run_cli("generate random-cube '" + file.string() + "' --points 200 --seed 7");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const CliResult s = run_cli("stats '" + file.string() + "' --json --stats full");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(json_number(s.out, "cells"), 6 + 3 * 200);
  EXPECT_EQ(json_number(s.out, "vertices"), 8 + 200);
  EXPECT_EQ(json_number(s.out, "model_faces"), 6);
  EXPECT_GT(json_number(s.out, "non_delaunay_facets"), 0);  // no swaps were made
}

TEST(Cli, TheNonDelaunayCountIsMadeOnlyWithStatsFull) {
  TempDir dir;
  const auto file = dir / "hole.msh", out = dir / "out.msh", report = dir / "r.json";
  ASSERT_EQ(run_cli("generate hole '" + file.string() + "'").exit_code, 0);
  for (const char* json : {"", " --json"}) {
    const CliResult basic = run_cli("stats '" + file.string() + "'" + json);
    ASSERT_EQ(basic.exit_code, 0) << basic.err;
    EXPECT_EQ(basic.out.find("on-Delaunay"), std::string::npos) << basic.out;
    EXPECT_EQ(basic.out.find("non_delaunay"), std::string::npos) << basic.out;
    const CliResult full = run_cli("stats '" + file.string() + "' --stats full" + json);
    ASSERT_EQ(full.exit_code, 0) << full.err;
    EXPECT_NE(full.out.find(*json ? "non_delaunay_facets" : "non-Delaunay facets"), std::string::npos) << full.out;
  }
  const std::string swap = "swap '" + file.string() + "' '" + out.string() + "' --report '" + report.string() + "'";
  const CliResult full = run_cli(swap + " --stats full");
  ASSERT_EQ(full.exit_code, 0) << full.err;
  EXPECT_NE(full.out.find("non-Delaunay facets"), std::string::npos) << full.out;
  EXPECT_NE(slurp(report).find("non_delaunay_facets"), std::string::npos);
  const CliResult basic = run_cli(swap);
  ASSERT_EQ(basic.exit_code, 0) << basic.err;
  EXPECT_EQ(basic.out.find("non-Delaunay"), std::string::npos) << basic.out;
  EXPECT_EQ(slurp(report).find("non_delaunay_facets"), std::string::npos);
  for (const std::string& command : {"stats '" + file.string() + "' --stats fast", swap + " --stats"}) {
    const CliResult bad = run_cli(command);
    EXPECT_EQ(bad.exit_code, 2) << command;
    EXPECT_NE(bad.err.find("--stats"), std::string::npos) << bad.err;
  }
}

TEST(Cli, OnATerminalEachStepIsNamedAndItsLineClearedElseNothing) {
  TempDir dir;
  const auto in = dir / "hole.msh", out = dir / "out.msh";
  ASSERT_EQ(run_cli("generate hole '" + in.string() + "'").exit_code, 0);
  const std::string swap = "'" + std::string(MESHSWAP_BINARY) + "' swap '" + in.string() + "' '" + out.string() + "'";
  // script(1) runs the command on a terminal of its own and copies what it shows.
  const CliResult shown = run_shell("script -qec \"" + swap + "\" /dev/null");
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  for (const std::string& step :
       std::vector<std::string>{"reading " + in.string() + "...", "measuring the result and writing " + out.string() + "..."})
    EXPECT_NE(shown.out.find("\r\033[K" + step), std::string::npos) << step << " in " << shown.out;
  EXPECT_NE(shown.out.find("...\r\033[K" + in.string() + " -> "), std::string::npos) << "cleared before the result";
  const CliResult piped = run_cli("swap '" + in.string() + "' '" + out.string() + "'");
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err.find("reading"), std::string::npos) << piped.err;
  EXPECT_EQ(piped.err.find('\r'), std::string::npos) << piped.err;
}

TEST(Cli, GenerateIntoMissingDirectoryFailsWithoutOutput) {
  TempDir dir;
  const auto file = dir / "no" / "such" / "dir.msh";
  const CliResult g = run_cli("generate random-cube '" + file.string() + "' --points 10");
  EXPECT_EQ(g.exit_code, 3) << g.err;
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(Cli, GenerateIsDeterministic) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate random-cube '" + (dir / "a.msh").string() + "' --points 300 --seed 3").exit_code, 0);
  ASSERT_EQ(run_cli("generate random-cube '" + (dir / "b.msh").string() + "' --points 300 --seed 3").exit_code, 0);
  EXPECT_EQ(slurp(dir / "a.msh"), slurp(dir / "b.msh"));
}

TEST(Cli, GenerateLayoutSplitIsTheDefault) {
  TempDir dir;
  ASSERT_EQ(run_cli("generate random-cube '" + (dir / "a.msh").string() + "' --points 300 --seed 3").exit_code, 0);
  ASSERT_EQ(run_cli("generate random-cube '" + (dir / "b.msh").string() + "' --points 300 --seed 3 --layout split").exit_code, 0);
  EXPECT_EQ(slurp(dir / "a.msh"), slurp(dir / "b.msh"));
}

// 1000 points: round(cbrt(1000)) - 1 = 9 small cubes per axis, 10^3 vertices, 6 * 9^3 tets.
TEST(Cli, GenerateGridLayoutThenStatsAndSwap) {
  TempDir dir;
  const auto cube = dir / "grid.msh", out = dir / "out.msh", report = dir / "r.json";
  const CliResult g = run_cli("generate random-cube '" + cube.string() + "' --layout grid --points 1000 --seed 5");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const CliResult s = run_cli("stats '" + cube.string() + "' --json --stats full");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(json_number(s.out, "cells"), 6 * 9 * 9 * 9);
  EXPECT_EQ(json_number(s.out, "vertices"), 10 * 10 * 10);
  EXPECT_EQ(json_number(s.out, "model_faces"), 6);
  EXPECT_GT(json_number(s.out, "non_delaunay_facets"), 0);
  const CliResult w = run_cli("swap '" + cube.string() + "' '" + out.string() +
                              "' --criterion delaunay,max-min-sine --report '" + report.string() + "'");
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const std::string json = slurp(report);
  EXPECT_EQ(json_number(json, "cells_before"), 6 * 9 * 9 * 9);
  EXPECT_GT(json_number(json, "swaps"), 0);
  const CliResult after = run_cli("stats '" + out.string() + "' --json");
  ASSERT_EQ(after.exit_code, 0) << after.err;
  EXPECT_EQ(json_number(after.out, "vertices"), 10 * 10 * 10);
  EXPECT_GT(json_number(after.out, "mean_min_sine"), json_number(s.out, "mean_min_sine"));
}

TEST(Cli, GenerateLayoutMistakesAreUsageErrorsWithoutOutput) {
  TempDir dir;
  const auto file = dir / "out.msh";
  const CliResult bad = run_cli("generate random-cube '" + file.string() + "' --layout hexagonal");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--layout"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("hexagonal"), std::string::npos) << bad.err;
  const CliResult other_kind = run_cli("generate hole '" + file.string() + "' --layout grid");
  EXPECT_EQ(other_kind.exit_code, 2);
  EXPECT_NE(other_kind.err.find("--layout 'grid'"), std::string::npos) << other_kind.err;
  EXPECT_EQ(run_cli("generate random-cube '" + file.string() + "' --layout").exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(Cli, SwapRepairsThePoorHoleMeshAndReports) {
  TempDir dir;
  const auto poor = dir / "hole.msh", good = dir / "good.msh", out = dir / "out.msh", report = dir / "r.json";
  ASSERT_EQ(run_cli("generate hole '" + poor.string() + "'").exit_code, 0);
  ASSERT_EQ(run_cli("generate hole '" + good.string() + "' --good").exit_code, 0);
  const CliResult g = run_cli("stats '" + good.string() + "' --json --stats full");
  const CliResult p = run_cli("stats '" + poor.string() + "' --json --stats full");
  EXPECT_EQ(json_number(g.out, "non_delaunay_facets"), 0);  // gmsh's mesh is Delaunay
  EXPECT_GT(json_number(p.out, "non_delaunay_facets"), 100);  // the degraded one is far from it
  EXPECT_LT(json_number(p.out, "min_angle"), 1.0);
  const CliResult s = run_cli("swap '" + poor.string() + "' '" + out.string() + "' --criterion delaunay,max-min-sine --report '" +
                              report.string() + "'");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("before"), std::string::npos);
  const std::string json = slurp(report);
  for (const char* key : {"dim", "cells_before", "cells_after", "swaps", "steps", "swap_seconds", "linkage",
                          "quality_before", "quality_after", "passes", "criterion"}) {
    EXPECT_NE(json.find(std::string("\"") + key + "\""), std::string::npos) << key;
  }
  EXPECT_NE(json.find("\"linkage\": \"native\""), std::string::npos);
  EXPECT_NE(json.find("\"db\": \"ours\""), std::string::npos);
  EXPECT_EQ(json_number(json, "cells_before"), json_number(json, "cells_after"));
  EXPECT_GT(json_number(json, "swaps"), 100);
  const CliResult after = run_cli("stats '" + out.string() + "' --json --stats=full");
  EXPECT_EQ(json_number(after.out, "non_delaunay_facets"), 0);
  EXPECT_GT(json_number(after.out, "min_angle"), 30.0);
}

TEST(Cli, AMeshScaledByAPowerOfTwoWithinTheRangeSwapsAsAtScaleOne) {
  // Every measure is a ratio of products: scaled by 2^k, exactly, it is the same double as at
  // scale 1 while no product overflows or underflows, which the range of the coordinates a
  // file may hold (quality/coordinate_range.hpp) promises. Near its ends the swap must make
  // the same choices, cell for cell, under every criterion, 3D and 2D.
  TempDir dir;
  const auto cube = dir / "cube.msh", square = dir / "square.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + cube.string() + "' --points 400").exit_code, 0);
  ASSERT_EQ(run_cli("generate circle '" + square.string() + "'").exit_code, 0);
  for (const auto& [in, criteria] : {std::pair{cube, std::string("delaunay,max-min-sine")},
                                     std::pair{cube, std::string("min-max-angle")},
                                     std::pair{square, std::string("delaunay,min-max-angle")}}) {
    const io::MeshData given = io::read_mesh(in);
    const auto out = dir / "out.msh";
    ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + out.string() + "' --criterion " + criteria).exit_code, 0);
    const io::MeshData at_one = io::read_mesh(out);
    for (const int exponent : {96, -96}) {  // 2^96 ~ 7.9e28, 2^-96 ~ 1.3e-29
      SCOPED_TRACE(criteria + " at 2^" + std::to_string(exponent));
      io::MeshData scaled = given;
      for (double& x : scaled.xyz) x = std::ldexp(x, exponent);
      const auto scaled_in = dir / "scaled.msh", scaled_out = dir / "scaled-out.msh";
      io::write_mesh(scaled, scaled_in);
      const CliResult r = run_cli("swap '" + scaled_in.string() + "' '" + scaled_out.string() + "' --criterion " + criteria);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const io::MeshData swapped = io::read_mesh(scaled_out);
      EXPECT_EQ(swapped.cells, at_one.cells);
      EXPECT_EQ(swapped.cell_class, at_one.cell_class);
    }
  }
}

TEST(Cli, StatsCountsEveryDistinctFaceWithoutADatabase) {
  // `stats` measures the mesh read, as no database is built for it: the count of faces (2D:
  // edges) is the cells' distinct facets, counted here by their sorted vertices.
  TempDir dir;
  const auto cube = dir / "cube.msh", hole = dir / "hole.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + cube.string() + "' --points 300").exit_code, 0);
  ASSERT_EQ(run_cli("generate hole '" + hole.string() + "'").exit_code, 0);
  for (const auto& file : {cube, hole}) {
    const io::MeshData m = io::read_mesh(file);
    const auto per = static_cast<std::size_t>(m.dim + 1);
    std::set<std::array<std::uint32_t, 3>> faces;
    for (std::size_t c = 0; c < m.cell_count(); ++c)
      for (std::size_t skip = 0; skip < per; ++skip) {
        std::array<std::uint32_t, 3> f{0, 0, 0};
        for (std::size_t k = 0, n = 0; k < per; ++k)
          if (k != skip) f[n++] = m.cells[per * c + k];
        const auto order = [&f](std::size_t i, std::size_t j) {
          if (f[j] < f[i]) std::swap(f[i], f[j]);
        };
        order(0, 1);
        if (per == 4) order(1, 2), order(0, 1);
        faces.insert(f);
      }
    const CliResult r = run_cli("stats '" + file.string() + "' --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(json_number(r.out, "facets"), static_cast<double>(faces.size())) << file;
    EXPECT_EQ(json_number(r.out, "cells"), static_cast<double>(m.cell_count())) << file;
  }
}

TEST(Cli, SwapIsDeterministicAndIdempotent) {
  TempDir dir;
  const auto poor = dir / "c.msh", a = dir / "a.msh", b = dir / "b.msh", again = dir / "again.msh", r = dir / "r.json";
  ASSERT_EQ(run_cli("generate circle '" + poor.string() + "'").exit_code, 0);
  ASSERT_EQ(run_cli("swap '" + poor.string() + "' '" + a.string() + "' --criterion min-max-angle").exit_code, 0);
  ASSERT_EQ(run_cli("swap '" + poor.string() + "' '" + b.string() + "' --criterion min-max-angle").exit_code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  ASSERT_EQ(run_cli("swap '" + a.string() + "' '" + again.string() + "' --criterion min-max-angle --report '" + r.string() + "'").exit_code, 0);
  EXPECT_EQ(json_number(slurp(r), "swaps"), 0);
}

TEST(Cli, SwapMistakesAreUsageOrInputErrorsWithoutOutput) {
  TempDir dir;
  const auto cube = dir / "cube.msh", out = dir / "out.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + cube.string() + "' --points 20").exit_code, 0);
  EXPECT_EQ(run_cli("swap '" + cube.string() + "' '" + out.string() + "' --criterion fastest").exit_code, 2);
  EXPECT_EQ(run_cli("swap '" + cube.string() + "'").exit_code, 2);
  for (const char* bad : {"--max-edge-ring 33", "--max-edge-ring 2", "--only-worse-than 0", "--only-worse-than 90",
                          "--only-worse-than ten", "--time-limit 0", "--time-limit -1", "--time-limit 1s"}) {
    const CliResult r = run_cli("swap '" + cube.string() + "' '" + out.string() + "' " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find(std::string(bad).substr(0, std::string(bad).find(' '))), std::string::npos) << bad << r.err;
  }
  EXPECT_EQ(run_cli("swap '" + (dir / "missing.msh").string() + "' '" + out.string() + "'").exit_code, 3);
  const std::string text = slurp(cube);
  const auto cut = dir / "cut.msh";
  std::ofstream(cut, std::ios::binary) << text.substr(0, text.size() / 2);
  const CliResult truncated = run_cli("swap '" + cut.string() + "' '" + out.string() + "'");
  EXPECT_EQ(truncated.exit_code, 3);
  EXPECT_NE(truncated.err.find(cut.string()), std::string::npos) << truncated.err;
  EXPECT_NE(truncated.err.find("truncated"), std::string::npos) << truncated.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, Swap3DReportsSwapsByKind) {
  TempDir dir;
  const auto cube = dir / "cube.msh", out = dir / "out.vtk", report = dir / "r.json";
  ASSERT_EQ(run_cli("generate random-cube '" + cube.string() + "' --points 300").exit_code, 0);
  const CliResult s = run_cli("swap '" + cube.string() + "' '" + out.string() +
                              "' --criterion delaunay,max-min-sine --boundary-mutable --report '" + report.string() + "'");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const std::string json = slurp(report);
  EXPECT_NE(json.find("\"by_kind\""), std::string::npos);
  EXPECT_GT(json_number(json, "2-3"), 0);
  EXPECT_EQ(json_number(json, "dim"), 3);
  EXPECT_TRUE(std::filesystem::exists(out));
}

TEST(Cli, StatsOfRand1MatchesIndependentFigures) {
  const char* data = std::getenv("MESHSWAP_SHARED_DATA");
  const std::filesystem::path rand1 = data ? std::filesystem::path(data) / "rand1.vtk" : "";
  if (!data || !std::filesystem::exists(rand1)) GTEST_SKIP() << "rand1.vtk not found beside the project (../shared/data)";
  const CliResult s = run_cli("stats '" + rand1.string() + "' --json");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  // Computed with meshio and numpy, independently of this code.
  EXPECT_EQ(json_number(s.out, "cells"), 5104);
  EXPECT_NEAR(json_number(s.out, "min_angle"), 0.3224, 1e-3);
  EXPECT_NEAR(json_number(s.out, "max_angle"), 178.9667, 1e-3);
  EXPECT_EQ(json_number(s.out, "cells_min_below_10"), 724);
  EXPECT_EQ(json_number(s.out, "cells_max_above_160"), 654);
  EXPECT_NEAR(json_number(s.out, "mean_min_sine"), 0.391, 1e-3);
  // The counts by angle, from the same independent computation. 52 tets have their smallest
  // dihedral at 30 degrees to within 1e-4 (a structured part of the mesh): either side of 30
  // by rounding.
  EXPECT_EQ(json_number(s.out, "5"), 212);
  EXPECT_EQ(json_number(s.out, "10"), 724);
  EXPECT_EQ(json_number(s.out, "20"), 2233);
  EXPECT_NEAR(json_number(s.out, "30"), 3550, 52);
  EXPECT_EQ(json_number(s.out, "150"), 1358);
  EXPECT_EQ(json_number(s.out, "160"), 654);
  EXPECT_EQ(json_number(s.out, "170"), 161);
}

/// --time-limit: a swap stopped at the limit says so, exits 0 and writes a whole mesh (read
/// back and checked by stats), improved where each swap improves (max-min-sine alone: the
/// mesh's smallest dihedral sine, that of its smallest or its largest angle, never falls).
TEST(Cli, ATimeLimitStopsWithAWholeImprovedMesh) {
  TempDir dir;
  const auto cube = dir / "cube.msh", out = dir / "out.msh", report = dir / "r.json";
  ASSERT_EQ(run_cli("generate random-cube '" + cube.string() + "' --points 4000").exit_code, 0);
  const CliResult s = run_cli("swap '" + cube.string() + "' '" + out.string() +
                              "' --criterion max-min-sine --time-limit 0.01 --report '" + report.string() + "'");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("(stopped at the time limit)"), std::string::npos) << s.out;
  EXPECT_NE(slurp(report).find("\"time_limit_hit\": true"), std::string::npos);
  const CliResult before = run_cli("stats '" + cube.string() + "' --json");
  const CliResult after = run_cli("stats '" + out.string() + "' --json");
  ASSERT_EQ(after.exit_code, 0) << after.err;
  const auto worst_sine = [](const std::string& json) {
    constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180;
    return std::min(std::sin(json_number(json, "min_angle") * kRadiansPerDegree),
                    std::sin(json_number(json, "max_angle") * kRadiansPerDegree));
  };
  EXPECT_GT(worst_sine(after.out), worst_sine(before.out));
  const CliResult free = run_cli("swap '" + cube.string() + "' '" + out.string() + "' --criterion max-min-sine");
  EXPECT_EQ(free.out.find("time limit"), std::string::npos);
}

/// The tets of a file, each as its sorted vertex numbers (the file's .vtk cells).
std::set<std::array<std::uint32_t, 4>> tets_of(const std::filesystem::path& file) {
  const io::MeshData d = io::read_mesh(file);
  std::set<std::array<std::uint32_t, 4>> out;
  for (std::size_t c = 0; c < d.cell_count(); ++c) {
    std::array<std::uint32_t, 4> t{d.cells[4 * c], d.cells[4 * c + 1], d.cells[4 * c + 2], d.cells[4 * c + 3]};
    std::sort(t.begin(), t.end());
    out.insert(t);
  }
  return out;
}

std::size_t kept(const std::set<std::array<std::uint32_t, 4>>& before, const std::set<std::array<std::uint32_t, 4>>& after) {
  std::size_t n = 0;
  for (const auto& t : before) n += after.count(t);
  return n;
}

/// --only-worse-than: the work stays around the bad tets. Most of the input's tets are kept
/// (where the whole swap replaces many more), and the count of tets under the angle falls.
/// The input: the Delaunay mesh of random points, a few percent of its tets under 10 degrees.
TEST(Cli, OnlyWorseThanLeavesMostOfTheMeshAsItWas) {
  TempDir dir;
  const auto split = dir / "split.vtk", cube = dir / "cube.vtk", focused = dir / "focused.vtk",
             whole = dir / "whole.vtk";
  ASSERT_EQ(run_cli("generate random-cube '" + split.string() + "' --points 3000").exit_code, 0);
  ASSERT_EQ(run_cli("swap '" + split.string() + "' '" + cube.string() + "' --criterion delaunay").exit_code, 0);
  ASSERT_EQ(run_cli("swap '" + cube.string() + "' '" + focused.string() +
                    "' --criterion max-min-sine --only-worse-than 10").exit_code, 0);
  ASSERT_EQ(run_cli("swap '" + cube.string() + "' '" + whole.string() + "' --criterion max-min-sine").exit_code, 0);
  const auto start = tets_of(cube);
  const std::size_t kept_focused = kept(start, tets_of(focused)), kept_whole = kept(start, tets_of(whole));
  EXPECT_GT(kept_focused, start.size() / 2);
  EXPECT_LT(kept_whole, kept_focused);
  const CliResult before = run_cli("stats '" + cube.string() + "' --json");
  const CliResult after = run_cli("stats '" + focused.string() + "' --json");
  EXPECT_LT(json_number(after.out, "10"), json_number(before.out, "10"));
}

}  // namespace
}  // namespace meshswap::testing

namespace meshswap::testing {
namespace {

/// --db cgal: the file loaded into CGAL and swapped there gives the cells and the
/// classification --db ours gives (listed in another order), in 2D and 3D, by every linkage
/// (bypass, glue: the interfaces over CGAL; remote: a meshswap-server --db cgal).
TEST(Cli, SwapInCgalGivesTheSameCellsAsInOurs) {
  TempDir dir;
  const auto in = dir / "in.msh", ours = dir / "ours.msh", cgal = dir / "cgal.msh";
  for (const std::string& kind : {std::string("random-cube --points 300 --seed 5"), std::string("hole")}) {
    ASSERT_EQ(run_cli("generate " + kind.substr(0, kind.find(' ')) + " '" + in.string() + "'" +
                      (kind.find(' ') == std::string::npos ? "" : kind.substr(kind.find(' '))))
                  .exit_code,
              0);
    const std::string options = " --criterion delaunay,max-min-sine" + std::string(kind == "hole" ? "" : " --boundary-mutable");
    ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + ours.string() + "'" + options).exit_code, 0);
    std::vector<std::string> ways{" --linkage native", " --linkage bypass", " --linkage glue --call-pattern single",
                                  " --linkage remote --spawn-server"};
    if (kind == "hole") ways.push_back(" --linkage remote --spawn-server --call-pattern single");  // the slow one once
    for (const std::string& way : ways) {
      const auto report = dir / "report.json";
      const CliResult r = run_cli("swap '" + in.string() + "' '" + cgal.string() + "'" + options + way +
                                  " --db cgal --report '" + report.string() + "'");
      ASSERT_EQ(r.exit_code, 0) << kind << way << ": " << r.err;
      EXPECT_NE(slurp(report).find("\"db\": \"cgal\""), std::string::npos);
      EXPECT_TRUE(as_sets(io::read_mesh(ours)) == as_sets(io::read_mesh(cgal))) << kind << way;
      std::filesystem::remove(cgal);
    }
  }
}

TEST(Cli, ARemoteCgalNeedsItsOwnServerAndAnUnknownDatabaseIsAUsageError) {
  TempDir dir;
  const auto cube = dir / "cube.msh", out = dir / "out.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + cube.string() + "' --points 50").exit_code, 0);
  const CliResult connect = run_cli("swap '" + cube.string() + "' '" + out.string() +
                                    "' --db cgal --linkage remote --connect unix:" + (dir / "none.sock").string());
  EXPECT_EQ(connect.exit_code, 2);
  EXPECT_NE(connect.err.find("needs --spawn-server"), std::string::npos) << connect.err;
  EXPECT_EQ(run_cli("swap '" + cube.string() + "' '" + out.string() + "' --db moab").exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, AMeshCgalCannotHoldIsBadInputNamingTheFile) {
  TempDir dir;
  const auto two = dir / "two.mesh", out = dir / "out.msh";
  std::ofstream(two) << "MeshVersionFormatted 2\nDimension 3\nVertices\n8\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
                        "5 0 0 1\n6 0 0 1\n5 1 0 1\n5 0 1 1\nTetrahedra\n2\n1 2 3 4 1\n5 6 7 8 1\nEnd\n";
  const CliResult r = run_cli("swap '" + two.string() + "' '" + out.string() + "' --db cgal");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(two.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("one piece"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(run_cli("swap '" + two.string() + "' '" + out.string() + "'").exit_code, 0);  // ours holds it
}

}  // namespace
}  // namespace meshswap::testing

namespace meshswap::testing {
namespace {

/// --threads: the same output file, byte for byte, for any number of threads and by every
/// linkage (a small cube cut into small patches, so that it is cut at all); CGAL's the same
/// cells. A bad count is a usage error.
TEST(Cli, SwapOnThreadsGivesOneFileForAnyCountAndEveryLinkage) {
  TempDir dir;
  const auto in = dir / "in.msh", first = dir / "first.msh", out = dir / "out.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + in.string() + "' --points 1200 --seed 3").exit_code, 0);
  const std::string swap = "swap '" + in.string() + "' '";
  const std::string options = "' --criterion delaunay,max-min-sine --boundary-mutable --patch-cells 300";
  const CliResult one = run_cli(swap + first.string() + options + " --threads 1");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  for (const std::string& way : {std::string(" --threads 2"), std::string(" --threads 3"), std::string(" --threads 8"),
                                 std::string(" --threads all"), std::string(" --threads 2 --linkage bypass"),
                                 std::string(" --threads 2 --linkage glue --call-pattern single"),
                                 std::string(" --threads 2 --linkage remote --spawn-server")}) {
    const CliResult r = run_cli(swap + out.string() + options + way);
    ASSERT_EQ(r.exit_code, 0) << way << ": " << r.err;
    EXPECT_EQ(slurp(out), slurp(first)) << way;
    std::filesystem::remove(out);
  }
  const CliResult cgal = run_cli(swap + out.string() + options + " --threads 2 --db cgal");
  ASSERT_EQ(cgal.exit_code, 0) << cgal.err;
  EXPECT_TRUE(as_sets(io::read_mesh(out)) == as_sets(io::read_mesh(first))) << "--db cgal";
  std::filesystem::remove(out);
  for (const std::string& bad : {std::string(" --threads 0"), std::string(" --threads many"), std::string(" --threads")}) {
    EXPECT_EQ(run_cli(swap + out.string() + options + bad).exit_code, 2) << bad;
    EXPECT_FALSE(std::filesystem::exists(out)) << bad;
  }
}

}  // namespace
}  // namespace meshswap::testing
