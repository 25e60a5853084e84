// WorstFirstQueue pops by (key, push order), whether a face came with start() or push():
// checked against a plain sort of everything pushed, with pushes between pops. sort_by_key,
// which sorts the starting faces, against std::sort. What upcoming() names ahead.
#include <algorithm>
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
  queue.start({0, 1, 2, 3, 4}, [&](int face) { return keys[static_cast<std::size_t>(face)]; });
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

TEST(SortByKey, SameAsStdSortByKeyThenPayload) {
  // Many ties, both zeros, infinities, negatives, tiny and huge magnitudes.
  std::mt19937_64 rng(42);
  const std::vector<double> pool = {0.0, -0.0, 1.0, -1.0, 0.5, 1e-300, -1e-300, 3e300, -3e300,
                                    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                    std::numeric_limits<double>::denorm_min(), 0.25, 0.2500000000000001};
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

}  // namespace
}  // namespace meshswap::testing
