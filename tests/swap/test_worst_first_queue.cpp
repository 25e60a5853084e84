// WorstFirstQueue pops by (key, push order), whether a face came with start() or push():
// checked against a plain sort of everything pushed, with pushes between pops.
#include <algorithm>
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
  std::vector<swap::WorstFirstQueue<int>::Entry> start;
  std::vector<std::pair<double, int>> waiting;  // (key, face); faces are numbered in push order
  int next_face = 0;
  for (; next_face < 200; ++next_face) {
    start.push_back({static_cast<double>(key(random)), next_face});
    waiting.emplace_back(start.back().key, next_face);
  }
  queue.start(start);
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

}  // namespace
}  // namespace meshswap::testing
