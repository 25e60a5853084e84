// The four linkages give the same mesh, byte for byte, in both call patterns: the command line
// run as a user runs it (remote: a real meshswap-server process spawned by a real client).
#include <cstdlib>
#include <map>

#include <gtest/gtest.h>

#include "run_cli.hpp"

namespace meshswap::testing {
namespace {

struct Case {
  std::string name;
  std::string criteria;
  std::string extra;  // more swap options
};

const char* kWays[][2] = {{"bypass", "single"}, {"bypass", "block"}, {"glue", "single"},
                          {"glue", "block"},    {"remote", "single"}, {"remote", "block"}};

/// Swaps `in` natively and every other way; each output must equal the native one.
void expect_same_output_every_way(const std::filesystem::path& in, const Case& c, const TempDir& dir) {
  const auto native = dir / (c.name + "-native.msh");
  const std::string common = " --criterion " + c.criteria + " " + c.extra;
  const CliResult n = run_cli("swap '" + in.string() + "' '" + native.string() + "'" + common);
  ASSERT_EQ(n.exit_code, 0) << n.err;
  const std::string expected = slurp(native);
  ASSERT_FALSE(expected.empty());
  for (const auto& way : kWays) {
    const std::string linkage = way[0], pattern = way[1];
    const auto out = dir / (c.name + "-" + linkage + "-" + pattern + ".msh");
    const auto report = dir / (c.name + "-" + linkage + "-" + pattern + ".json");
    std::string args = "swap '" + in.string() + "' '" + out.string() + "'" + common + " --linkage " + linkage +
                       " --call-pattern " + pattern + " --report '" + report.string() + "'";
    if (linkage == "remote") args += " --spawn-server";
    const CliResult r = run_cli(args);
    ASSERT_EQ(r.exit_code, 0) << linkage << " " << pattern << ": " << r.err;
    EXPECT_TRUE(slurp(out) == expected) << c.name << ": " << linkage << " " << pattern << " differs from native";
    const std::string json = slurp(report);
    EXPECT_NE(json.find("\"linkage\": \"" + linkage + "\""), std::string::npos) << json.substr(0, 400);
    EXPECT_NE(json.find("\"call_pattern\": \"" + pattern + "\""), std::string::npos);
  }
}

TEST(Linkages, HoleIsTheSameEveryWay) {
  TempDir dir;
  const auto in = dir / "hole-poor.msh";
  ASSERT_EQ(run_cli("generate hole '" + in.string() + "'").exit_code, 0);
  expect_same_output_every_way(in, {"hole", "delaunay", ""}, dir);
}

TEST(Linkages, CircleIsTheSameEveryWay) {
  TempDir dir;
  const auto in = dir / "circle-poor.msh";
  ASSERT_EQ(run_cli("generate circle '" + in.string() + "'").exit_code, 0);
  expect_same_output_every_way(in, {"circle", "delaunay", ""}, dir);
}

TEST(Linkages, Rand1IsTheSameEveryWay) {
  const char* data = std::getenv("MESHSWAP_SHARED_DATA");
  const auto in = std::filesystem::path(data ? data : "") / "rand1.vtk";
  if (!data || !std::filesystem::exists(in)) GTEST_SKIP() << "rand1.vtk not found beside the project (../shared/data)";
  TempDir dir;
  expect_same_output_every_way(in, {"rand1", "delaunay,max-min-sine", "--boundary-mutable"}, dir);
}

// Worst first block by block (--block-faces): a face's block comes from its coordinates, so
// every linkage works through the same blocks in the same order. ~4,300 faces in blocks of
// 128: 3 blocks along each axis.
TEST(Linkages, BlockByBlockIsTheSameEveryWay) {
  TempDir dir;
  const auto in = dir / "grid.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + in.string() + "' --points 512 --layout grid").exit_code, 0);
  expect_same_output_every_way(in, {"grid-blocks", "delaunay,max-min-sine", "--block-faces 128"}, dir);
}

TEST(Linkages, RemoteNeedsAServerToTalkTo) {
  TempDir dir;
  const auto in = dir / "cube.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + in.string() + "' --points 50").exit_code, 0);
  const CliResult usage = run_cli("swap '" + in.string() + "' '" + (dir / "o.msh").string() + "' --linkage remote");
  EXPECT_EQ(usage.exit_code, 2) << usage.err;
  const CliResult gone = run_cli("swap '" + in.string() + "' '" + (dir / "o.msh").string() +
                                 "' --linkage remote --connect unix:" + (dir / "nobody.sock").string());
  EXPECT_EQ(gone.exit_code, 4) << gone.err;
  EXPECT_NE(gone.err.find("nobody.sock"), std::string::npos) << gone.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o.msh"));
}

}  // namespace
}  // namespace meshswap::testing
