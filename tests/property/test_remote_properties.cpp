// The swap properties through the remote linkage: a random two-region mesh written to a file,
// swapped by this process through the Stubs over a socket to a spawned meshswap-server
// (which reads and writes the files), read back and compared with the file it came from.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "db/convert.hpp"
#include "io/mesh_io.hpp"
#include "linkage.hpp"
#include "mesh_invariants.hpp"
#include "random_meshes.hpp"
#include "remote_run.hpp"
#include "spawned_server.hpp"

namespace meshswap::testing {
namespace {

using swap::Criterion;
using views::CallPattern;

class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "meshswap-property-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make a scratch directory");
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

void expect_remote_keeps_the_mesh_whole(const io::MeshData& start, bool boundary_mutable) {
  SCOPED_TRACE(describe(start));
  ScratchDir dir;
  const auto in = dir / "in.msh";
  io::write_mesh(start, in);
  const MeshInvariants before = invariants_of(io::read_mesh(in));
  ASSERT_TRUE(before.problems.empty()) << before.problems.front();

  cli::SwapPlan plan;
  plan.criteria = {Criterion::delaunay, Criterion::max_min_sine};
  plan.boundary_mutable = boundary_mutable;
  const bool fixed_boundary = start.dim == 2 || !boundary_mutable;
  cli::SpawnedServer server(MESHSWAP_SERVER_BINARY);
  for (CallPattern pattern : {CallPattern::single, CallPattern::block}) {
    SCOPED_TRACE(cli::call_pattern_name(pattern));
    const auto out = dir / (std::string("out-") + cli::call_pattern_name(pattern) + ".msh");
    const cli::SwapRun run = cli::run_remote(in.string(), out.string(), {server.address(), false, ""}, {pattern, false}, plan);
    EXPECT_GT(run.swaps(), 0u);
    std::cout << describe(start) << ", " << cli::call_pattern_name(pattern) << ": " << run.swaps() << " swaps in "
              << run.seconds << " s\n";
    const io::MeshData end = io::read_mesh(out);
    const db::MeshDb db = db::from_mesh_data(end);
    ASSERT_TRUE(db.is_valid()) << db.problems().front();
    for (const std::string& broken : swap_broke(before, invariants_of(end), fixed_boundary)) ADD_FAILURE() << broken;
  }
}

// The paper's call pattern over a socket costs milliseconds per swap: a small cube.
TEST(RemoteSwapProperties, TwoRegionCube) { expect_remote_keeps_the_mesh_whole(random_cube_mesh(11, 2, 120), true); }

TEST(RemoteSwapProperties, TwoRegionSquare) { expect_remote_keeps_the_mesh_whole(random_square_mesh(12, 2), false); }

}  // namespace
}  // namespace meshswap::testing
