// Property tests: random meshes of random sizes (seeded), every criterion, every in-process
// linkage and call pattern. After swapping, whatever the way: the database is valid, no cell
// is inverted, the vertices have not moved, and the volume, the region volumes, the boundary
// and the interfaces between regions are what they were; and every way gives native's mesh.
// Nothing is compared with a value computed beforehand by the code under test: each mesh
// is compared with itself before the swap (mesh_invariants.hpp).
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "api/mesh_instance.hpp"
#include "db/convert.hpp"
#include "linkage.hpp"
#include "mesh_invariants.hpp"
#include "random_meshes.hpp"
#include "random_plan.hpp"

namespace meshswap::testing {
namespace {

using cli::Linkage;
using swap::Criterion;
using views::CallPattern;

enum class Shape { cube, square };

struct Case {
  Shape shape;
  int regions;
  std::uint64_t seed;
};

std::string case_label(const Case& c) {
  return std::string(c.shape == Shape::cube ? "Cube" : "Square") + std::to_string(c.regions) + "RegionsSeed" +
         std::to_string(c.seed);
}
std::string case_name(const ::testing::TestParamInfo<Case>& info) { return case_label(info.param); }
void PrintTo(const Case& c, std::ostream* os) { *os << case_label(c); }

struct Way {
  Linkage linkage;
  CallPattern pattern;
};

const Way kWays[] = {{Linkage::native, CallPattern::block},  {Linkage::bypass, CallPattern::single},
                     {Linkage::bypass, CallPattern::block},  {Linkage::glue, CallPattern::single},
                     {Linkage::glue, CallPattern::block}};

const std::vector<std::vector<Criterion>> kCriteria = {{Criterion::delaunay},
                                                       {Criterion::max_min_sine},
                                                       {Criterion::min_max_angle},
                                                       {Criterion::delaunay, Criterion::max_min_sine}};

std::string way_name(const Way& w) {
  return std::string(cli::linkage_name(w.linkage)) + "/" + cli::call_pattern_name(w.pattern);
}

cli::SwapPlan plan_for(const Case& c, const std::vector<Criterion>& criteria) {
  return random_plan(c.seed * 7919 + 1, criteria);
}

io::MeshData make_mesh(const Case& c) {
  return c.shape == Shape::cube ? random_cube_mesh(c.seed, c.regions) : random_square_mesh(c.seed, c.regions);
}

class SwapProperties : public ::testing::TestWithParam<Case> {};

TEST_P(SwapProperties, EveryCriterionEveryWayKeepsTheMeshWhole) {
  const Case c = GetParam();
  const io::MeshData start = make_mesh(c);
  SCOPED_TRACE(describe(start));
  ASSERT_TRUE(db::from_mesh_data(start).is_valid()) << db::from_mesh_data(start).problems().front();
  const MeshInvariants before = invariants_of(start);
  ASSERT_TRUE(before.problems.empty()) << "the generated mesh: " << before.problems.front();

  std::size_t swaps = 0;
  for (const auto& criteria : kCriteria) {
    const cli::SwapPlan plan = plan_for(c, criteria);
    const bool fixed_boundary = c.shape == Shape::square || !plan.boundary_mutable;
    io::MeshData native;
    for (const Way& way : kWays) {
      SCOPED_TRACE(criteria_name(criteria) + " " + way_name(way) + (plan.recursion ? "" : " no-recursion") +
                   (fixed_boundary ? "" : " boundary-mutable") + " ring " + std::to_string(plan.max_edge_ring) +
                   (plan.edge_swapping ? "" : " no-edge-swap"));
      auto mesh = std::make_shared<api::MeshInstance>(db::from_mesh_data(start));
      const cli::SwapRun run = cli::run_in_process(mesh, way.linkage, {way.pattern, false}, plan);
      ASSERT_EQ(run.steps.size(), criteria.size());
      ASSERT_TRUE(mesh->db().is_valid()) << mesh->db().problems().front();
      const io::MeshData end = db::to_mesh_data(mesh->db());
      for (const std::string& broken : swap_broke(before, invariants_of(end), fixed_boundary)) ADD_FAILURE() << broken;
      if (way.linkage == Linkage::native) {
        native = end;
        swaps += run.swaps();
        // Swapping ends only where no swap would improve: a second run of the last
        // criterion on the result swaps nothing.
        cli::SwapPlan again = plan;
        again.criteria = {criteria.back()};
        EXPECT_EQ(cli::run_swaps(mesh->db(), again).swaps(), 0u) << "a second run still swaps";
      } else {
        EXPECT_EQ(end.cells, native.cells) << "not the mesh native made";
        EXPECT_EQ(end.cell_class, native.cell_class);
        EXPECT_EQ(end.facets, native.facets);
        EXPECT_EQ(end.facet_class, native.facet_class);
      }
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_GT(swaps, 0u) << "nothing was swapped: the case tests nothing";
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (Shape shape : {Shape::cube, Shape::square}) {
    for (int regions : {1, 2}) {
      for (std::uint64_t seed : {1u, 2u, 3u}) out.push_back({shape, regions, seed});
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Random, SwapProperties, ::testing::ValuesIn(cases()), case_name);

}  // namespace
}  // namespace meshswap::testing
