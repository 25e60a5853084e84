// Skipping what cannot have changed (Swap3DSettings::skip_unchanged: TouchClock, EdgeMemo,
// and the worst-first passes' holding back of unchanged faces) must give the very swaps that
// trying everything again gives: the same cells, in the same slots, for every criterion, on
// meshes of one and two regions, with the worst-first passes over the mesh as one block and
// in blocks (Swap3DSettings::faces_per_block). And the count of faces left wanting a swap,
// which ends the Delaunay sweeps, against a count from scratch.
#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "db/convert.hpp"
#include "db/native_view_3d.hpp"
#include "gen/random_cube.hpp"
#include "quality/delaunay.hpp"
#include "support/edge_memo.hpp"
#include "support/entity_values.hpp"
#include "support/touch_clock.hpp"
#include "swap3d/swapper3d.hpp"
#include "two_region_cube.hpp"

namespace meshswap::testing {
namespace {

using swap::Criterion;

struct Outcome {
  io::MeshData mesh;
  swap::Swap3DResult result;
};

Outcome swapped(const io::MeshData& start, Criterion c, bool skip, bool boundary_mutable,
                std::size_t faces_per_block) {
  db::MeshDb db = db::from_mesh_data(start);
  db::NativeView3D view(db, db.sets().root(), std::nullopt);
  swap::Swap3DSettings settings;
  settings.choice = {c, nullptr};
  settings.boundary_mutable = boundary_mutable;
  settings.skip_unchanged = skip;
  settings.faces_per_block = faces_per_block;
  settings.blocked_from_faces = 0;
  swap::Swapper3D<db::NativeView3D> swapper(view, settings);
  swap::Swap3DResult r = swapper.swap_all();
  return {db::to_mesh_data(db), r};
}

class SkippingChangesNothing : public ::testing::TestWithParam<std::tuple<Criterion, int>> {};

TEST_P(SkippingChangesNothing, SameCellsSameCounts) {
  const auto [criterion, seed] = GetParam();
  for (bool two : {false, true}) {
    const auto points = std::size_t{400};
    const auto s = static_cast<std::uint64_t>(seed);
    const io::MeshData start = two ? two_region_cube(points, s) : gen::random_cube(points, s);
    // ~2,500 faces: 64 a block makes 27 blocks.
    for (const auto& [boundary_mutable, faces_per_block] : {std::pair{false, 0}, {true, 0}, {false, 64}, {true, 64}}) {
      const auto per_block = static_cast<std::size_t>(faces_per_block);
      const Outcome all = swapped(start, criterion, false, boundary_mutable, per_block);
      const Outcome skipping = swapped(start, criterion, true, boundary_mutable, per_block);
      ASSERT_GT(all.result.swaps, 0u);
      EXPECT_EQ(skipping.result.swaps, all.result.swaps);
      EXPECT_EQ(skipping.result.passes, all.result.passes);
      EXPECT_EQ(skipping.result.by_kind, all.result.by_kind);
      EXPECT_EQ(skipping.mesh.cells, all.mesh.cells)
          << "two regions " << two << ", mutable " << boundary_mutable << ", faces per block " << per_block;
      EXPECT_EQ(skipping.mesh.facets, all.mesh.facets);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryCriterion, SkippingChangesNothing,
                         ::testing::Combine(::testing::Values(Criterion::delaunay, Criterion::max_min_sine,
                                                              Criterion::min_max_angle),
                                            ::testing::Values(1, 2, 3)));

// A Delaunay sweep is not made once no face is left wanting a swap (swapper3d.hpp): the count
// it keeps must be that of the faces a count from scratch finds not locally Delaunay.
TEST(FacesLeftWanting, AreTheFacesLeftNotLocallyDelaunay) {
  std::size_t some_left = 0, none_left = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const io::MeshData start = gen::random_cube(400, seed);
    for (bool boundary_mutable : {false, true}) {
      db::MeshDb db = db::from_mesh_data(start);
      db::NativeView3D view(db, db.sets().root(), std::nullopt);
      swap::Swap3DSettings settings;
      settings.choice = {Criterion::delaunay, nullptr};
      settings.boundary_mutable = boundary_mutable;
      swap::Swapper3D<db::NativeView3D> swapper(view, settings);
      ASSERT_GT(swapper.swap_all().swaps, 0u);
      const io::MeshData end = db::to_mesh_data(db);
      const std::size_t left = quality::count_non_delaunay_facets(3, end.xyz, end.cells);
      EXPECT_EQ(swapper.faces_left_wanting(), left) << "seed " << seed << ", mutable " << boundary_mutable;
      ++(left > 0 ? some_left : none_left);
    }
  }
  EXPECT_GT(some_left, 0u);  // both cases are met
  EXPECT_GT(none_left, 0u);
}

TEST(EntityValues, DenseAndHashedAgree) {
  const auto identity = [](std::uint32_t i) { return std::size_t{i}; };
  swap::EntityValues<std::uint32_t, int, decltype(identity)> dense(-1, identity);
  swap::EntityValues<std::uint32_t, int> hashed(-1);
  for (std::uint32_t i : {5u, 0u, 70u, 5u}) {
    dense.set(i, static_cast<int>(i) * 2);
    hashed.set(i, static_cast<int>(i) * 2);
  }
  dense.clear(70);
  hashed.clear(70);
  for (std::uint32_t i = 0; i < 100; ++i) {
    EXPECT_EQ(dense.get(i), hashed.get(i)) << i;
    EXPECT_EQ(dense.get(i), (i == 0 || i == 5) ? static_cast<int>(i) * 2 : -1) << i;
  }
}

// Indices in several chunks (a chunk is one huge page: 2^18 eight-byte values), set out of
// order, against a std::map: set values read back, every other index reads absent, and a
// clear beyond what was ever set changes nothing.
TEST(EntityValues, DenseValuesAcrossChunksAgreeWithAMap) {
  const auto identity = [](std::uint64_t i) { return std::size_t(i); };
  swap::EntityValues<std::uint64_t, std::uint64_t, decltype(identity)> dense(0, identity);
  std::map<std::uint64_t, std::uint64_t> expected;
  const std::uint64_t chunk = swap::kHugePage / sizeof(std::uint64_t);
  const std::vector<std::uint64_t> order = {3, chunk * 3 + 17, chunk - 1, chunk, 5 * chunk / 2, 1, chunk * 3 + 16};
  for (std::uint64_t i : order) {
    dense.set(i, i + 1);
    expected[i] = i + 1;
  }
  dense.clear(chunk * 9);  // never set: stays absent
  dense.clear(chunk);
  expected.erase(chunk);
  for (std::uint64_t i : order) EXPECT_EQ(dense.get(i), expected.count(i) ? expected[i] : 0u) << i;
  std::size_t set_seen = 0;
  for (std::uint64_t i = 0; i < chunk * 4; i += 1 + (i % 7919)) {
    if (dense.get(i) != 0) ++set_seen;
    EXPECT_EQ(dense.get(i), expected.count(i) ? expected[i] : 0u) << i;
  }
  for (const auto& [i, value] : expected) EXPECT_EQ(dense.get(i), value) << i;
  EXPECT_EQ(dense.get(chunk * 9), 0u);
  EXPECT_EQ(dense.get(chunk * 100), 0u);
  EXPECT_GT(set_seen, 0u);  // the sparse walk met some set values
}

TEST(TouchClock, AStampIsLaterThanEveryTickBeforeIt) {
  swap::TouchClock<int> clock;
  const auto start = clock.now();
  EXPECT_FALSE(clock.touched_after(7, 0));  // never touched
  clock.tick();
  clock.touch(7);
  EXPECT_TRUE(clock.touched_after(7, start));
  EXPECT_FALSE(clock.touched_after(7, clock.now()));
  EXPECT_FALSE(clock.touched_after(8, start));
}

TEST(EdgeMemo, EitherOrderNamesTheSameEdge) {
  swap::EdgeMemo<int, std::uint64_t> memo;
  EXPECT_EQ(memo.last_failure(1, 2), 0u);
  memo.failed(2, 1, 5);
  EXPECT_EQ(memo.last_failure(1, 2), 5u);
  EXPECT_EQ(memo.last_failure(2, 1), 5u);
  EXPECT_EQ(memo.last_failure(1, 3), 0u);
  memo.failed(1, 2, 9);
  EXPECT_EQ(memo.last_failure(2, 1), 9u);
}

}  // namespace
}  // namespace meshswap::testing
