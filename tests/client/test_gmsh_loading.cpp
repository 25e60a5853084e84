// gmsh is loaded only by a run that needs it (io/gmsh_calls.hpp): the dynamic loader's own
// account (LD_DEBUG=files) of what a run maps, and a run whose plugin cannot be loaded.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_cli.hpp"

namespace meshswap::testing {
namespace {

/// Whether the run mapped gmsh's library (the loader names each object it opens on stderr).
bool loads_gmsh(const std::string& args) {
  const CliResult r = run_cli(args, "LD_DEBUG=files ");
  EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
  return r.err.find("libgmsh.so") != std::string::npos;
}

class GmshLoading : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(run_cli("generate random-cube '" + cube41.string() + "' --points 200 --seed 1").exit_code, 0);
    ASSERT_EQ(run_cli("swap '" + cube41.string() + "' '" + cube22.string() + "' --format msh22").exit_code, 0);
    ASSERT_EQ(run_cli("swap '" + cube41.string() + "' '" + cube_vtk.string() + "'").exit_code, 0);
  }
  TempDir dir;
  const std::filesystem::path cube41 = dir / "cube.msh", cube22 = dir / "cube22.msh", cube_vtk = dir / "cube.vtk";
};

TEST_F(GmshLoading, OnlyARunThatNeedsGmshLoadsIt) {
  EXPECT_FALSE(loads_gmsh("--help"));
  EXPECT_FALSE(loads_gmsh("stats '" + cube_vtk.string() + "'"));
  EXPECT_FALSE(loads_gmsh("swap '" + cube41.string() + "' '" + (dir / "out.msh").string() + "'"));
  EXPECT_TRUE(loads_gmsh("stats '" + cube22.string() + "'")) << "gmsh reads .msh 2.2";
  EXPECT_TRUE(loads_gmsh("generate hole '" + (dir / "hole.msh").string() + "'")) << "gmsh meshes the hole";
}

TEST_F(GmshLoading, WithoutThePluginWhatNeedsGmshIsAClearErrorAndTheRestRuns) {
  const std::string missing = (dir / "no-such-plugin.so").string();
  const std::string without = "MESHSWAP_GMSH_PLUGIN='" + missing + "' ";
  const auto out = dir / "out.msh";
  const CliResult read = run_cli("swap '" + cube22.string() + "' '" + out.string() + "'", without);
  EXPECT_EQ(read.exit_code, 3) << read.err;
  EXPECT_NE(read.err.find(cube22.string()), std::string::npos) << read.err;
  EXPECT_NE(read.err.find("gmsh plugin (" + missing + ") could not be loaded"), std::string::npos) << read.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written";

  const CliResult generate = run_cli("generate hole '" + out.string() + "'", without);
  EXPECT_EQ(generate.exit_code, 1) << generate.err;
  EXPECT_NE(generate.err.find("gmsh plugin (" + missing + ") could not be loaded"), std::string::npos) << generate.err;
  EXPECT_EQ(generate.err.find("internal error"), std::string::npos) << "an installation's fault: " << generate.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written";

  const CliResult ours = run_cli("swap '" + cube41.string() + "' '" + out.string() + "'", without);
  EXPECT_EQ(ours.exit_code, 0) << "a .msh 4.1 file needs no gmsh: " << ours.err;
  EXPECT_TRUE(std::filesystem::exists(out));
  std::filesystem::remove(out);

  // The server starts without gmsh, says so, and refuses only what gmsh would read.
  const std::string remote = "' --linkage remote --spawn-server";
  const CliResult served22 = run_cli("swap '" + cube22.string() + "' '" + out.string() + remote, without);
  EXPECT_EQ(served22.exit_code, 3) << served22.err;
  EXPECT_NE(served22.err.find("could not be loaded"), std::string::npos) << served22.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written";
  const CliResult served41 = run_cli("swap '" + cube41.string() + "' '" + out.string() + remote, without);
  EXPECT_EQ(served41.exit_code, 0) << served41.err;
  EXPECT_TRUE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace meshswap::testing
