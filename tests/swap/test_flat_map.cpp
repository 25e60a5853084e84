// FlatMap against std::unordered_map, through random insertions and erasures on few keys (so
// that runs collide and erasures land inside them; erasure moves entries back, the part most
// easily wrong), on keys that differ in their low or in their high halves.
#include "support/flat_map.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <unordered_map>

namespace meshswap::swap {
namespace {

TEST(FlatMap, AgreesWithAMapThroughRandomInsertionsAndErasures) {
  std::mt19937_64 random(9);
  FlatMap<std::uint64_t, std::uint64_t> flat;
  std::unordered_map<std::uint64_t, std::uint64_t> map;
  // Few distinct keys, so that runs collide and erasures land inside them; two key shapes.
  const auto some_key = [&] {
    const std::uint64_t k = random() % 3000;
    return random() % 2 ? k : (k << 32) | 5;
  };
  for (int round = 0; round < 300'000; ++round) {
    const std::uint64_t key = some_key();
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
  FlatMap<std::uint64_t, int> map;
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
}  // namespace meshswap::swap
