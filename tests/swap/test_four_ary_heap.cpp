// FourAryHeap pops what std::priority_queue pops, through random pushes and pops, with
// duplicates among the values.
#include "support/four_ary_heap.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <queue>
#include <random>
#include <vector>

namespace meshswap::swap {
namespace {

TEST(FourAryHeap, PopsWhatABinaryHeapPops) {
  std::mt19937 random(5);
  FourAryHeap<int> heap;
  std::priority_queue<int, std::vector<int>, std::greater<int>> reference;
  for (int round = 0; round < 200'000; ++round) {
    if (reference.empty() || random() % 3 != 0) {
      const int value = static_cast<int>(random() % 1000);  // many duplicates
      heap.push(value);
      reference.push(value);
    } else {
      ASSERT_EQ(heap.top(), reference.top()) << "round " << round;
      heap.pop();
      reference.pop();
    }
    ASSERT_EQ(heap.size(), reference.size());
  }
  while (!reference.empty()) {
    ASSERT_EQ(heap.top(), reference.top());
    heap.pop();
    reference.pop();
  }
  EXPECT_TRUE(heap.empty());
}

TEST(FourAryHeap, PopsInOrderDownToEmpty) {
  FourAryHeap<int> heap;
  for (int v : {5, 3, 9, 1, 1, 7, 0, 8, 2, 6, 4}) heap.push(v);
  std::vector<int> popped;
  while (!heap.empty()) {
    popped.push_back(heap.top());
    heap.pop();
  }
  EXPECT_EQ(popped, (std::vector<int>{0, 1, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
}

}  // namespace
}  // namespace meshswap::swap
