// Property tests of the parallel swap (swap/parallel/): random cubes cut into many small
// patches, every criterion, 1, 2, 3 and 8 threads, every in-process linkage and call
// pattern. Whatever the number of threads and the way: the same mesh, cell for cell and in
// the same order; the database valid; the vertices, volumes, boundary and interfaces what
// they were (mesh_invariants.hpp); and the swap ended where the serial kernel finds nothing
// left to swap (every face was tried inside a patch after its last change, and failed).
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "api/mesh_instance.hpp"
#include "db/convert.hpp"
#include "linkage.hpp"
#include "mesh_invariants.hpp"
#include "parallel/patch_rounds.hpp"
#include "random_meshes.hpp"
#include "random_plan.hpp"

namespace meshswap::testing {
namespace {

using cli::Linkage;
using swap::Criterion;
using views::CallPattern;

struct Case {
  int regions;
  std::uint64_t seed;
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  return "Cube" + std::to_string(info.param.regions) + "RegionsSeed" + std::to_string(info.param.seed);
}

const std::vector<std::vector<Criterion>> kPatchCriteria = {{Criterion::delaunay},
                                                            {Criterion::max_min_sine},
                                                            {Criterion::min_max_angle},
                                                            {Criterion::delaunay, Criterion::max_min_sine}};

// Patches of ~150 cells: a few thousand cells make dozens of patches, and most faces lie
// near a seam in some round.
constexpr std::size_t kCellsPerPatch = 150;

cli::SwapPlan plan_for(const Case& c, const std::vector<Criterion>& criteria, unsigned threads) {
  cli::SwapPlan plan = random_plan(c.seed * 104729 + 3, criteria);
  plan.threads = threads;
  plan.cells_per_patch = kCellsPerPatch;
  return plan;
}

struct Swapped {
  io::MeshData mesh;
  std::size_t swaps = 0;
};

Swapped swap_in_process(const io::MeshData& start, const cli::SwapPlan& plan, Linkage linkage, CallPattern pattern) {
  auto mesh = std::make_shared<api::MeshInstance>(db::from_mesh_data(start));
  const cli::SwapRun run = cli::run_in_process(mesh, linkage, {pattern, false}, plan);
  EXPECT_TRUE(mesh->db().is_valid()) << mesh->db().problems().front();
  return {db::to_mesh_data(mesh->db()), run.swaps()};
}

void expect_same_mesh(const io::MeshData& a, const io::MeshData& b) {
  EXPECT_EQ(a.cells, b.cells) << "other cells, or in another order";
  EXPECT_EQ(a.cell_class, b.cell_class);
  EXPECT_EQ(a.facets, b.facets);
  EXPECT_EQ(a.facet_class, b.facet_class);
}

class PatchProperties : public ::testing::TestWithParam<Case> {};

TEST_P(PatchProperties, AnyThreadsAnyWayGiveOneWholeMesh) {
  const Case c = GetParam();
  const io::MeshData start = random_cube_mesh(c.seed, c.regions, 1500);
  SCOPED_TRACE(describe(start));
  const MeshInvariants before = invariants_of(start);
  ASSERT_TRUE(before.problems.empty()) << before.problems.front();
  ASSERT_TRUE(swap::cuts_into_patches(start.cell_count(), {1, kCellsPerPatch, 8, false})) << "one patch: tests nothing";

  for (const auto& criteria : kPatchCriteria) {
    const cli::SwapPlan one = plan_for(c, criteria, 1);
    SCOPED_TRACE(plan_name(one));
    const Swapped first = swap_in_process(start, one, Linkage::native, CallPattern::block);
    for (const std::string& broken : swap_broke(before, invariants_of(first.mesh), !one.boundary_mutable)) {
      ADD_FAILURE() << broken;
    }
    EXPECT_GT(first.swaps, 0u) << "nothing was swapped: the case tests nothing";

    // Where the patches stopped, the serial kernel (the whole mesh at once) finds nothing.
    cli::SwapPlan serial = one;
    serial.threads = 0;
    serial.criteria = {criteria.back()};
    db::MeshDb again = db::from_mesh_data(first.mesh);
    EXPECT_EQ(cli::run_swaps(again, serial).swaps(), 0u) << "the serial kernel still swaps";

    for (unsigned threads : {2u, 3u, 8u}) {
      SCOPED_TRACE(std::to_string(threads) + " threads");
      expect_same_mesh(swap_in_process(start, plan_for(c, criteria, threads), Linkage::native,
                                       CallPattern::block)
                           .mesh,
                       first.mesh);
    }
    const cli::SwapPlan two = plan_for(c, criteria, 2);
    for (Linkage linkage : {Linkage::bypass, Linkage::glue}) {
      for (CallPattern pattern : {CallPattern::single, CallPattern::block}) {
        SCOPED_TRACE(std::string(cli::linkage_name(linkage)) + "/" + cli::call_pattern_name(pattern));
        expect_same_mesh(swap_in_process(start, two, linkage, pattern).mesh, first.mesh);
      }
    }
    if (HasFailure()) return;
  }
}

INSTANTIATE_TEST_SUITE_P(Random, PatchProperties,
                         ::testing::Values(Case{1, 2}, Case{1, 5}, Case{2, 4}, Case{2, 13}), case_name);

}  // namespace
}  // namespace meshswap::testing
