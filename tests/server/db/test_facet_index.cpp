// FacetIndex: lookups through inserts, erases and rebuilds, and the memory its table keeps.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>

#include "db/facet_index.hpp"

namespace meshswap::db {
namespace {

FacetIndex::Key triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const std::uint32_t v[3] = {a, b, c};
  return FacetIndex::key_of(v, 3);
}

// Facet i is the triangle (i, i + 1, i + 2); any order of its vertices finds it.
TEST(FacetIndex, FindsEachFacetByItsVerticesInAnyOrder) {
  FacetIndex index;
  for (std::uint32_t i = 0; i < 500; ++i) index.insert(triangle(i, i + 1, i + 2), i);
  for (std::uint32_t i = 0; i < 500; ++i) {
    EXPECT_EQ(index.find(triangle(i + 2, i, i + 1)), i);
    EXPECT_EQ(index.find(triangle(i + 1, i + 2, i)), i);
  }
  EXPECT_EQ(index.find(triangle(0, 2, 4)), FacetIndex::kNotFound);
  EXPECT_EQ(index.size(), 500u);
}

// A swap's churn: a steady count of live facets, each erase followed by an insert of another
// key. Checked against a std::map throughout, and the table stays at the size its live count
// needs: the smallest power of two at least twice that count (1,000 live facets: 2,048).
TEST(FacetIndex, ChurnAtASteadyCountKeepsTheTableAtTwiceTheLiveCount) {
  FacetIndex index;
  std::map<FacetIndex::Key, std::uint32_t> model;
  std::mt19937 random(7);
  std::uint32_t next = 0;
  const auto add = [&] {
    const FacetIndex::Key k = triangle(next, next + 100000, next + 200000);
    index.insert(k, next);
    model[k] = next++;
  };
  for (int i = 0; i < 1000; ++i) add();
  for (int round = 0; round < 100000; ++round) {
    auto victim = model.begin();
    std::advance(victim, random() % model.size());
    index.erase(victim->first);
    model.erase(victim);
    add();
    ASSERT_LE(index.capacity(), 2048u) << "round " << round;
  }
  for (const auto& [key, facet] : model) ASSERT_EQ(index.find(key), facet);
  EXPECT_EQ(index.size(), model.size());
}

TEST(FacetIndex, ClearFreesTheTable) {
  FacetIndex index;
  for (std::uint32_t i = 0; i < 1000; ++i) index.insert(triangle(i, i + 1, i + 2), i);
  EXPECT_GT(index.capacity(), 0u);
  index.clear();
  EXPECT_EQ(index.capacity(), 0u);
  EXPECT_EQ(index.find(triangle(0, 1, 2)), FacetIndex::kNotFound);
}

}  // namespace
}  // namespace meshswap::db
