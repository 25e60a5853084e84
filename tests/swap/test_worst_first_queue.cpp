// WorstFirstQueue pops by (key, push order), whether a face came with start() or push():
// checked against a plain sort of everything pushed, with pushes between pops. sort_by_key,
// which sorts the starting faces, against std::sort. What upcoming() names ahead.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "swap3d/worst_first_queue.hpp"

namespace meshswap::testing {
namespace {

TEST(WorstFirstQueue, PopsByKeyThenPushOrder) {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> key(0, 20);  // few keys: many ties
  swap::WorstFirstQueue<int> queue;
  std::vector<int> start;
  std::vector<double> start_key;
  std::vector<std::pair<double, int>> waiting;  // (key, face); faces are numbered in push order
  int next_face = 0;
  for (; next_face < 200; ++next_face) {
    start.push_back(next_face);
    start_key.push_back(static_cast<double>(key(random)));
    waiting.emplace_back(start_key.back(), next_face);
  }
  queue.start(start, [&](int face) { return start_key[static_cast<std::size_t>(face)]; });
  std::vector<int> popped, expected;
  while (!queue.empty()) {
    const auto e = queue.pop();
    popped.push_back(e.face);
    const auto least = std::min_element(waiting.begin(), waiting.end());
    expected.push_back(least->second);
    EXPECT_EQ(e.key, least->first);
    waiting.erase(least);
    if (next_face < 400 && popped.size() % 2 == 0) {  // two pushes for every two pops, for a while
      for (int k = 0; k < 2; ++k, ++next_face) {
        const double pushed = static_cast<double>(key(random));
        queue.push(pushed, next_face);
        waiting.emplace_back(pushed, next_face);
      }
    }
  }
  EXPECT_EQ(popped, expected);
  EXPECT_EQ(popped.size(), 400u);
  EXPECT_TRUE(waiting.empty());
}

TEST(WorstFirstQueue, UpcomingNamesTheStartingFacesInTheOrderTheyWillPop) {
  swap::WorstFirstQueue<int> queue;
  const std::vector<double> keys{3, 1, 2, 1, 0};
  const std::vector<int> faces{0, 1, 2, 3, 4};
  queue.start(faces, [&](int face) { return keys[static_cast<std::size_t>(face)]; });
  ASSERT_NE(queue.upcoming(4), nullptr);
  EXPECT_EQ(*queue.upcoming(4), 0);
  EXPECT_EQ(queue.upcoming(5), nullptr);
  queue.push(0.5, 9);  // pushed faces are not named: upcoming looks at the starting faces only
  std::vector<int> named{*queue.upcoming(0)}, popped;
  while (!queue.empty()) {
    popped.push_back(queue.pop().face);
    if (const int* next = queue.upcoming(0)) named.push_back(*next);
  }
  EXPECT_EQ(popped, (std::vector<int>{4, 9, 1, 3, 2, 0}));
  EXPECT_EQ(named, (std::vector<int>{4, 1, 1, 3, 2, 0}));
}

// A queue started without some faces, which are revived now and then, pops what the queue
// started with all of them pops, less the faces held back and not revived before their turn;
// still_to_come says whether that turn has come.
TEST(WorstFirstQueue, RevivedFacesPopWhereTheyWouldHavePopped) {
  std::mt19937 random(11);
  std::uniform_int_distribution<int> key(0, 12);  // many ties, among starting, revived and pushed faces
  for (int round = 0; round < 20; ++round) {
    std::vector<double> start_key;
    std::vector<int> all, kept;
    std::vector<char> held;
    for (int f = 0; f < 300; ++f) {
      all.push_back(f);
      start_key.push_back(static_cast<double>(key(random)));
      held.push_back(random() % 3 == 0 ? 1 : 0);
      if (!held.back()) kept.push_back(f);
    }
    const auto key_of = [&](int f) { return start_key[static_cast<std::size_t>(f)]; };
    swap::WorstFirstQueue<int> whole, partial;
    whole.start(all, key_of);
    partial.start(kept, key_of, [](int f) { return static_cast<std::uint32_t>(f); });
    std::vector<char> popped(300, 0);  // by the whole queue
    int next_face = 300;
    while (!whole.empty()) {
      const auto e = whole.pop();
      if (e.face < 300) popped[static_cast<std::size_t>(e.face)] = 1;
      if (e.face < 300 && held[static_cast<std::size_t>(e.face)] == 1) continue;  // never revived: not in partial
      ASSERT_FALSE(partial.empty());
      const auto p = partial.pop();  // a face held back pops here only if revived in time
      ASSERT_EQ(p.face, e.face) << "round " << round;
      ASSERT_EQ(p.key, e.key);
      // Both queues at the same place (as while the kernel tries the face just popped):
      // revive a few held faces, push a face.
      for (int tries = 0; tries < 3; ++tries) {
        const auto h = static_cast<std::size_t>(random() % 300);
        if (held[h] != 1) continue;
        const bool to_come = partial.still_to_come(0, start_key[h], static_cast<std::uint32_t>(h));
        ASSERT_EQ(to_come, !popped[h]) << "face " << h;
        held[h] = 2;  // revived, or (already passed by the whole queue) passed over for good
        if (to_come) partial.revive(0, start_key[h], static_cast<std::uint32_t>(h), static_cast<int>(h));
      }
      if (next_face < 600 && random() % 2 == 0) {
        const double pushed = static_cast<double>(key(random));
        whole.push(pushed, next_face);
        partial.push(pushed, next_face);
        ++next_face;
      }
    }
    EXPECT_TRUE(partial.empty());
  }
}

// Keys of every kind: both zeros, infinities, negatives, tiny and huge magnitudes.
std::vector<double> awkward_keys() {
  const double inf = std::numeric_limits<double>::infinity();
  return {0.0,  -0.0,   1.0, -1.0, 0.5, 1e-300, -1e-300, 3e300, -3e300, inf, -inf, std::numeric_limits<double>::denorm_min(),
          0.25, 0.2500000000000001};
}

TEST(SortByKey, SameAsStdSortByKeyThenPayload) {
  // Many ties among awkward keys.
  std::mt19937_64 rng(42);
  const std::vector<double> pool = awkward_keys();
  for (std::size_t n : {0u, 1u, 2u, 17u, 1000u, 20000u}) {
    std::vector<std::pair<double, std::size_t>> items;
    for (std::size_t i = 0; i < n; ++i) {
      const bool from_pool = rng() % 2 == 0;
      const double key = from_pool ? pool[rng() % pool.size()] : std::uniform_real_distribution<double>(-2, 2)(rng);
      items.push_back({key, i});
    }
    auto expected = items;
    // std::sort by (key, payload); -0.0 == 0.0 there, so ties across the two zeros go by payload.
    std::sort(expected.begin(), expected.end());
    swap::sort_by_key(items);
    ASSERT_EQ(items.size(), expected.size());
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(items[i].second, expected[i].second) << "n = " << n << ", place " << i;
    }
  }
}

TEST(OrderedBits, OrderAsTheDoublesAndComeBackAsThemselves) {
  const std::vector<double> keys = awkward_keys();
  for (double x : keys) {
    const double back = swap::from_ordered_bits(swap::ordered_bits(x));
    EXPECT_EQ(back, x);
    EXPECT_FALSE(std::signbit(back) && x == 0) << "-0.0 comes back as 0.0";
    for (double y : keys) {
      EXPECT_EQ(swap::ordered_bits(x) < swap::ordered_bits(y), x < y) << x << " " << y;
      EXPECT_EQ(swap::ordered_bits(x) == swap::ordered_bits(y), x == y) << x << " " << y;
    }
  }
}

// The heap keeps its keys packed (worst_first_queue.hpp's Ranked): each pops in its place and
// comes back as it was pushed.
TEST(WorstFirstQueue, KeysOfAnySignAndMagnitudePopInOrderAndComeBackAsPushed) {
  std::mt19937_64 rng(5);
  const std::vector<double> pool = awkward_keys();
  swap::WorstFirstQueue<int> queue;
  queue.start(std::vector<int>{}, [](int) { return 0.0; });
  std::vector<std::pair<double, int>> pushed;
  for (int face = 0; face < 3000; ++face) {
    const bool from_pool = rng() % 2 == 0;
    const double key = from_pool ? pool[rng() % pool.size()] : std::uniform_real_distribution<double>(-2, 2)(rng);
    queue.push(std::uint32_t(face % 3), key, face);
    pushed.emplace_back(key, face);
  }
  // By (block, key, push order); -0.0 == 0.0, so ties across the two zeros go by push order.
  std::stable_sort(pushed.begin(), pushed.end(), [](const auto& a, const auto& b) {
    return a.second % 3 != b.second % 3 ? a.second % 3 < b.second % 3 : a.first < b.first;
  });
  for (const auto& [key, face] : pushed) {
    ASSERT_FALSE(queue.empty());
    const auto e = queue.pop();
    EXPECT_EQ(e.face, face);
    EXPECT_EQ(e.key, key);
  }
  EXPECT_TRUE(queue.empty());
}

}  // namespace
}  // namespace meshswap::testing
