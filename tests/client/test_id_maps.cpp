// FlatMap and HandleIndex (the views' handle maps), against std::unordered_map: on handles
// shaped like the database's (kind, generation, index) and on adversarial ones (equal low or
// high halves); with handles listed twice and never listed; through random insertions and
// erasures (erasure moves entries back, the part most easily wrong).
#include <gtest/gtest.h>

#include <random>
#include <unordered_map>
#include <vector>

#include "support/flat_map.hpp"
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

TEST(FlatMap, AgreesWithAMapThroughRandomInsertionsAndErasures) {
  std::mt19937_64 random(9);
  swap::FlatMap<Id, std::uint64_t> flat;
  std::unordered_map<Id, std::uint64_t> map;
  // Few distinct keys, so that runs collide and erasures land inside them; two key shapes.
  const auto some_key = [&] {
    const Id k = random() % 3000;
    return random() % 2 ? k : (k << 32) | 5;
  };
  for (int round = 0; round < 300'000; ++round) {
    const Id key = some_key();
    switch (random() % 4) {
      case 0:
        flat.erase(key);
        map.erase(key);
        break;
      case 1: {
        const std::uint64_t value = random();
        const auto [at, inserted] = flat.try_emplace(key, value);
        const auto [it, map_inserted] = map.try_emplace(key, value);
        ASSERT_EQ(inserted, map_inserted);
        ASSERT_EQ(*at, it->second);
        break;
      }
      case 2:
        flat[key] = static_cast<std::uint64_t>(round);
        map[key] = static_cast<std::uint64_t>(round);
        break;
      default: {
        const std::uint64_t* found = flat.find(key);
        const auto it = map.find(key);
        ASSERT_EQ(found != nullptr, it != map.end()) << "round " << round;
        if (found) {
          ASSERT_EQ(*found, it->second);
        }
      }
    }
    ASSERT_EQ(flat.size(), map.size());
  }
  for (const auto& [key, value] : map) {
    ASSERT_TRUE(flat.contains(key));
    EXPECT_EQ(*flat.find(key), value);
  }
}

TEST(FlatMap, ReserveForgetsAndAnEmptyMapFindsNothing) {
  swap::FlatMap<Id, int> map;
  EXPECT_EQ(map.find(1), nullptr);
  map.erase(1);  // nothing to erase
  map[1] = 10;
  map[2] = 20;
  EXPECT_EQ(*map.find(2), 20);
  map.reserve(4);
  EXPECT_EQ(map.size(), 0u);
  EXPECT_FALSE(map.contains(1));
}

}  // namespace
}  // namespace meshswap::views
