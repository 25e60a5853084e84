// The parallel swap's rounds (swap/parallel/patch_rounds.hpp) on a soup of their own: the
// swaps handed on, and the soup they leave, are the same for any number of threads; made on
// the database in that order, they leave it valid. Also run under ThreadSanitizer (preset
// thread, README: Quick start).
#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "db/convert.hpp"
#include "db/native_view_3d.hpp"
#include "gen/jittered_grid.hpp"
#include "gen/random_cube.hpp"
#include "parallel/patch_rounds.hpp"
#include "parallel/view_patches.hpp"

namespace meshswap::swap {
namespace {

using Soup = ViewSoup<db::NativeView3D>;

// Everything a run hands on and leaves, to compare runs by.
struct RunRecord {
  std::vector<std::uint64_t> old_ids;
  std::vector<std::array<std::uint32_t, 4>> new_cells;
  std::vector<std::uint64_t> first_ids;
  LargeVector<std::array<std::uint32_t, 4>> cells;
  LargeVector<std::uint64_t> ids;
  std::size_t swaps = 0, passes = 0;
};

RunRecord run(const io::MeshData& start, Criterion criterion, unsigned threads, bool check_db) {
  db::MeshDb mesh = db::from_mesh_data(start);
  db::NativeView3D view(mesh, mesh.sets().root(), std::nullopt);
  Soup soup(view, Soup::cells_of(view, view.faces_in_scope()));
  PatchSettings patches;
  patches.threads = threads;
  patches.cells_per_patch = 200;
  patches.fit_to_cells = false;  // a small mesh's cells are long beside small patches
  EXPECT_TRUE(cuts_into_patches(soup.soup().cell_count(), patches));
  PatchRounds rounds(soup.soup(), patches);
  Swap3DSettings settings;
  settings.choice = {criterion, nullptr};
  settings.boundary_mutable = true;
  RunRecord out;
  const Swap3DResult r = rounds.swap_all(settings, [&](const SwapLog& log) {
    out.old_ids.insert(out.old_ids.end(), log.old_ids.begin(), log.old_ids.end());
    out.new_cells.insert(out.new_cells.end(), log.new_cells.begin(), log.new_cells.end());
    out.first_ids.push_back(log.first_new_id);
    soup.make(log);
  });
  out.cells = soup.soup().cells;
  out.ids = soup.soup().ids;
  out.swaps = r.swaps;
  out.passes = r.passes;
  if (check_db) {
    EXPECT_TRUE(mesh.is_valid()) << mesh.problems().front();
    EXPECT_EQ(mesh.count(mesh.cell_type()), soup.soup().cell_count()) << "the soup is not the mesh";
  }
  return out;
}

void expect_same(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.old_ids, b.old_ids);
  EXPECT_EQ(a.new_cells, b.new_cells);
  EXPECT_EQ(a.first_ids, b.first_ids);
  EXPECT_TRUE(a.cells == b.cells);
  EXPECT_TRUE(a.ids == b.ids);
  EXPECT_EQ(a.swaps, b.swaps);
  EXPECT_EQ(a.passes, b.passes);
}

TEST(PatchRounds, AnyThreadsHandOnTheSameSwapsAndLeaveTheSameSoup) {
  const io::MeshData split = gen::random_cube(1200, 5);
  const io::MeshData grid = gen::jittered_grid_cube(1500, 6);
  for (const io::MeshData* start : {&split, &grid}) {
    for (Criterion c : {Criterion::delaunay, Criterion::max_min_sine, Criterion::min_max_angle}) {
      SCOPED_TRACE(std::string(criterion_name(c)) + (start == &split ? " split" : " grid"));
      const RunRecord one = run(*start, c, 1, true);
      EXPECT_GT(one.swaps, 0u);
      EXPECT_GT(one.passes, 1u) << "one round: no seam was worked on again";
      for (unsigned threads : {2u, 4u}) expect_same(run(*start, c, threads, threads == 2), one);
    }
  }
}

TEST(PatchRounds, AFailingUserMeasureStopsEveryThreadAndReachesTheCaller) {
  const io::MeshData start = gen::random_cube(1200, 7);
  db::MeshDb mesh = db::from_mesh_data(start);
  db::NativeView3D view(mesh, mesh.sets().root(), std::nullopt);
  Soup soup(view, Soup::cells_of(view, view.faces_in_scope()));
  PatchRounds rounds(soup.soup(), {2, 200, 8, false});
  // Fails on the first cell of the mesh's upper half: some patches run into it, others not.
  struct Failing : QualMeasure {
    double calc_quality(std::span<const std::array<double, 3>> cell) const override {
      if (cell[0][2] > 0.5) throw std::runtime_error("the user's measure failed");
      return 1;
    }
    bool should_minimize() const override { return false; }
  } failing;
  Swap3DSettings settings;
  settings.choice = {Criterion::user, &failing};
  EXPECT_THROW(rounds.swap_all(settings, [&](const SwapLog& log) { soup.make(log); }), std::runtime_error);
  EXPECT_TRUE(mesh.is_valid()) << mesh.problems().front();
}

}  // namespace
}  // namespace meshswap::swap

namespace meshswap::swap {
namespace {

using Soup = ViewSoup<db::NativeView3D>;

// A split cube's first cells span it: however many its cells, it is swapped as one patch; a
// jittered grid's cells are all small, and its box is cut.
TEST(PatchRounds, LongCellsKeepTheSoupWhole) {
  for (bool grid : {false, true}) {
    const io::MeshData start = grid ? gen::jittered_grid_cube(80000, 2) : gen::random_cube(40000, 2);
    db::MeshDb mesh = db::from_mesh_data(start);
    db::NativeView3D view(mesh, mesh.sets().root(), std::nullopt);
    Soup soup(view, Soup::cells_of(view, view.faces_in_scope()));
    PatchSettings patches;
    patches.cells_per_patch = 4096;
    EXPECT_TRUE(cuts_into_patches(soup.soup().cell_count(), patches)) << "by count alone";
    EXPECT_EQ(PatchRounds(soup.soup(), patches).cuts(), grid) << (grid ? "grid" : "split");
    EXPECT_EQ(blocks_cells_fit(soup.soup(), box_of(soup.soup())) > 1, grid);
  }
}

}  // namespace
}  // namespace meshswap::swap
