// HandleIndex: the block pattern's handle -> place table, against std::unordered_map on
// handles shaped like the database's (kind, generation, index) and on adversarial ones
// (equal low or high halves), with handles listed twice and handles never listed.
#include <gtest/gtest.h>

#include <random>
#include <unordered_map>
#include <vector>

#include "views/handle_index.hpp"

namespace meshswap::views {
namespace {

void expect_same_as_a_map(const std::vector<Id>& listed, const std::vector<Id>& asked) {
  const HandleIndex index(listed);
  std::unordered_map<Id, Local> map;
  for (std::size_t i = 0; i < listed.size(); ++i) map.emplace(listed[i], static_cast<Local>(i));  // first wins
  for (Id h : asked) {
    const auto it = map.find(h);
    ASSERT_EQ(index.find(h), it == map.end() ? kNoLocal : it->second) << "handle " << h;
  }
}

TEST(HandleIndex, AnswersAsAMapDoesForHandlesOfIndexAndGeneration) {
  std::mt19937_64 random(7);
  std::vector<Id> listed, asked;
  for (Id i = 0; i < 50'000; ++i) {
    const Id handle = (Id{3} << 56) | ((random() % 4) << 32) | i;  // kind, generation, index
    if (random() % 3 == 0) listed.push_back(handle);
    asked.push_back(handle);
  }
  for (std::size_t i = 0; i < 1000; ++i) listed.push_back(listed[random() % listed.size()]);  // twice: first place
  asked.push_back(0);
  expect_same_as_a_map(listed, asked);
}

TEST(HandleIndex, AnswersAsAMapDoesWhenHandlesDifferOnlyInOneHalf) {
  std::vector<Id> low, high;
  for (Id i = 1; i <= 20'000; ++i) {
    low.push_back(i);         // the high half 0
    high.push_back(i << 32);  // the low half 0
  }
  std::vector<Id> asked = low;
  asked.insert(asked.end(), high.begin(), high.end());
  expect_same_as_a_map(low, asked);
  expect_same_as_a_map(high, asked);
}

TEST(HandleIndex, AnEmptyIndexFindsNothing) {
  EXPECT_EQ(HandleIndex().find(42), kNoLocal);
  EXPECT_EQ(HandleIndex(std::vector<Id>{}).find(0), kNoLocal);
}

TEST(HandleIndex, InsertKeepsTheFirstPlaceAndReserveForgets) {
  HandleIndex index;
  index.reserve(3);
  index.insert(10, 0);
  index.insert(10, 1);
  index.insert(11, 2);
  EXPECT_EQ(index.find(10), 0u);
  EXPECT_EQ(index.find(11), 2u);
  index.reserve(1);
  EXPECT_EQ(index.find(10), kNoLocal);
}

}  // namespace
}  // namespace meshswap::views
