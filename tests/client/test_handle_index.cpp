// HandleIndex: the block pattern's handle -> place table, against std::unordered_map on
// handles shaped like the database's (kind, generation, index) and on adversarial ones
// (equal low or high halves), with handles listed twice and handles never listed.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <unordered_map>
#include <vector>

#include "views/handle_index.hpp"

namespace meshswap::views {
namespace {

void expect_same_as_a_map(const std::vector<Id>& listed, const std::vector<Id>& asked, bool by_range = false) {
  const HandleIndex index(listed);
  ASSERT_EQ(index.looks_up_by_range(), by_range);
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

// A fresh database's handles: one kind and generation, indices from 0 with gaps (deleted
// entities), some listed twice; asked, every index around them and beyond both ends.
TEST(HandleIndex, AnswersAsAMapDoesForHandlesFillingARange) {
  std::mt19937_64 random(11);
  const Id base = (Id{3} << 56) | (Id{1} << 32);
  std::vector<Id> listed, asked{0, base - 1};
  for (Id i = 0; i < 50'000; ++i) {
    if (random() % 3 != 0) listed.push_back(base + i);
    asked.push_back(base + i);
  }
  std::shuffle(listed.begin(), listed.end(), random);
  for (std::size_t i = 0; i < 1000; ++i) listed.push_back(listed[random() % listed.size()]);  // twice: first place
  asked.push_back(base + 50'000);
  asked.push_back(base + 1'000'000);
  expect_same_as_a_map(listed, asked, true);
}

TEST(HandleIndex, AnswersAsAMapDoesWhenHandlesDifferOnlyInOneHalf) {
  std::vector<Id> low, high;
  for (Id i = 1; i <= 20'000; ++i) {
    low.push_back(i);         // the high half 0
    high.push_back(i << 32);  // the low half 0
  }
  std::vector<Id> asked = low;
  asked.insert(asked.end(), high.begin(), high.end());
  expect_same_as_a_map(low, asked, true);  // 1 .. 20,000: a range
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

TEST(HandleIndex, ReserveForgetsARangeTable) {
  const std::vector<Id> listed{5, 6, 7};
  HandleIndex index(listed);
  ASSERT_TRUE(index.looks_up_by_range());
  EXPECT_EQ(index.find(6), 1u);
  index.reserve(1);
  EXPECT_FALSE(index.looks_up_by_range());
  EXPECT_EQ(index.find(6), kNoLocal);
  index.insert(6, 9);
  EXPECT_EQ(index.find(6), 9u);
}

}  // namespace
}  // namespace meshswap::views
