// WorstFirstQueue with blocks pops by (block, key, push order): checked against the queue
// with every face in block 0 and the key block * 100 + key (exact in doubles for these small
// integers), with pushes into blocks below, at and above the one popping, and with faces held
// back and revived (still_to_come). BlockGrid: which block a face's vertices put it in.
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "swap3d/block_grid.hpp"
#include "swap3d/worst_first_queue.hpp"

namespace meshswap::testing {
namespace {

constexpr std::uint32_t kBlocks = 5;
constexpr int kKeys = 13;  // keys 0..12: many ties

double composite(int block, double key) { return block * 100.0 + key; }

// Faces 0..299 start (a third held back from the blocked queue when `hold`), more are pushed
// between pops. The blocked queue must pop, at every step, what the composite-keyed queue
// pops, less the held faces not revived before their turn.
void check_against_composite_keys(unsigned seed, bool hold) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> key(0, kKeys - 1), block(0, static_cast<int>(kBlocks) - 1);
  std::vector<double> start_key;
  std::vector<std::uint32_t> start_block;
  std::vector<int> all, kept;
  std::vector<char> held;
  for (int f = 0; f < 300; ++f) {
    all.push_back(f);
    start_key.push_back(key(random));
    start_block.push_back(static_cast<std::uint32_t>(block(random)));
    held.push_back(hold && random() % 3 == 0 ? 1 : 0);
    if (!held.back()) kept.push_back(f);
  }
  const auto at = [](auto& v, int f) { return v[static_cast<std::size_t>(f)]; };
  swap::WorstFirstQueue<int> whole;
  whole.start(all, [&](int f) { return composite(static_cast<int>(at(start_block, f)), at(start_key, f)); });
  swap::WorstFirstQueue<int> blocked;
  blocked.start(
      kept, kBlocks, [&](int f) { return at(start_block, f); }, [&](int f) { return at(start_key, f); },
      [](int f) { return static_cast<std::uint32_t>(f); });
  std::vector<char> popped(300, 0);  // by the whole queue
  std::vector<std::uint32_t> pushed_block;
  int next_face = 300;
  std::size_t pops = 0;
  while (!whole.empty()) {
    const auto e = whole.pop();
    if (e.face < 300) popped[static_cast<std::size_t>(e.face)] = 1;
    if (e.face < 300 && at(held, e.face) == 1) continue;  // never revived: not in the blocked queue
    ASSERT_FALSE(blocked.empty());
    const auto b = blocked.pop();
    ASSERT_EQ(b.face, e.face) << "seed " << seed << ", pop " << pops;
    const std::uint32_t face_block =
        b.face < 300 ? at(start_block, b.face) : pushed_block[static_cast<std::size_t>(b.face - 300)];
    ASSERT_EQ(composite(static_cast<int>(face_block), b.key), e.key);
    ++pops;
    for (int tries = 0; tries < 3; ++tries) {
      const auto h = static_cast<int>(random() % 300);
      if (at(held, h) != 1) continue;
      const bool to_come = blocked.still_to_come(at(start_block, h), at(start_key, h), static_cast<std::uint32_t>(h));
      ASSERT_EQ(to_come, !at(popped, h)) << "face " << h;
      held[static_cast<std::size_t>(h)] = 2;
      if (to_come) blocked.revive(at(start_block, h), at(start_key, h), static_cast<std::uint32_t>(h), h);
    }
    if (next_face < 700 && random() % 2 == 0) {  // any block: below, at or above the one popping
      const double k = key(random);
      const auto kb = static_cast<std::uint32_t>(block(random));
      whole.push(composite(static_cast<int>(kb), k), next_face);
      blocked.push(kb, k, next_face);
      pushed_block.push_back(kb);
      ++next_face;
    }
  }
  EXPECT_TRUE(blocked.empty());
  EXPECT_GT(pops, 300u);
}

TEST(WorstFirstQueueBlocks, PopBlockThenKeyThenPushOrder) {
  for (unsigned seed = 1; seed <= 10; ++seed) check_against_composite_keys(seed, false);
}

TEST(WorstFirstQueueBlocks, RevivedFacesPopWhereTheyWouldHavePopped) {
  for (unsigned seed = 21; seed <= 40; ++seed) check_against_composite_keys(seed, true);
}

TEST(BlockGrid, AFaceGoesByTheLowestCornerOfItsVerticesWhateverTheirOrder) {
  const swap::BlockGrid grid({0, 0, 0}, {4, 4, 4}, 4);  // blocks of side 1
  EXPECT_EQ(grid.blocks(), 64u);
  const swap::BlockGrid::Point p{2.5, 0.2, 3.9}, q{1.2, 3.0, 3.5}, r{3.9, 1.7, 3.1};
  const std::uint32_t expected = 1 + 4 * (0 + 4 * 3);  // corner (1.2, 0.2, 3.1)
  EXPECT_EQ(grid.block_of(p, q, r), expected);
  EXPECT_EQ(grid.block_of(r, p, q), expected);
  EXPECT_EQ(grid.block_of(q, r, p), expected);
  EXPECT_EQ(grid.block_of({0, 0, 0}, {0, 0, 0}, {0, 0, 0}), 0u);
  EXPECT_EQ(grid.block_of({4, 4, 4}, {4, 4, 4}, {4, 4, 4}), 63u);  // the far faces belong to the last blocks
  EXPECT_EQ(grid.block_of({-9, 9, 2}, {-9, 9, 2}, {-9, 9, 2}), 0 + 4 * (3 + 4 * 2));  // outside: nearest
}

TEST(BlockGrid, EachSlabHoldsItsLowSideButNotItsHighOne) {
  const swap::BlockGrid grid({0, 0, 0}, {4, 4, 4}, 4);  // slabs [0, 1), [1, 2), [2, 3), [3, 4]
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<double, std::uint32_t>> x_and_slab = {
      {0.0, 0},           {std::nextafter(1.0, 0.0), 0}, {1.0, 1}, {std::nextafter(1.0, 2.0), 1}, {2.0, 2}, {3.0, 3},
      {std::nextafter(4.0, 0.0), 3}, {4.0, 3}, {5.0, 3}, {-1.0, 0}, {nan, 0}};
  for (const auto& [x, slab] : x_and_slab) {
    const swap::BlockGrid::Point p{x, 0.5, 0.5};
    EXPECT_EQ(grid.block_of(p, p, p), slab) << "x = " << x;
  }
}

TEST(BlockGrid, BlocksOfAboutTheAskedSizeInMeshesOfAtLeastTheAskedSize) {
  EXPECT_EQ(swap::BlockGrid::blocks_per_axis(1000, 0, 0), 1u);
  EXPECT_EQ(swap::BlockGrid::blocks_per_axis(1000, 1000, 0), 1u);
  EXPECT_EQ(swap::BlockGrid::blocks_per_axis(3300, 1000, 0), 1u);  // cbrt 3.3 = 1.49
  EXPECT_EQ(swap::BlockGrid::blocks_per_axis(3400, 1000, 0), 2u);  // cbrt 3.4 = 1.504
  EXPECT_EQ(swap::BlockGrid::blocks_per_axis(64000, 1000, 0), 4u);
  EXPECT_EQ(swap::BlockGrid::blocks_per_axis(64000, 1000, 64000), 4u);
  EXPECT_EQ(swap::BlockGrid::blocks_per_axis(63999, 1000, 64000), 1u);  // below blocked_from: one block
  EXPECT_EQ(swap::BlockGrid().blocks(), 1u);
  const swap::BlockGrid flat({0, 0, 0}, {1, 1, 0}, 2);  // a flat box: every point on the one z slab
  EXPECT_EQ(flat.block_of({0.9, 0.9, 0}, {0.9, 0.9, 0}, {0.9, 0.9, 0}), 3u);
}

}  // namespace
}  // namespace meshswap::testing
