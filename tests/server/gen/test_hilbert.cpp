#include "gen/hilbert.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace meshswap::gen {
namespace {

// The curve visits every cell of the 2^bits grid once, each step to a face neighbour.
void expect_hilbert_curve(int bits) {
  const std::uint32_t side = 1u << bits;
  const std::uint64_t cells = std::uint64_t{side} * side * side;
  std::vector<std::array<std::uint32_t, 3>> at(cells);
  std::vector<bool> seen(cells, false);
  for (std::uint32_t x = 0; x < side; ++x) {
    for (std::uint32_t y = 0; y < side; ++y) {
      for (std::uint32_t z = 0; z < side; ++z) {
        const std::uint64_t key = hilbert_key({x, y, z}, bits);
        ASSERT_LT(key, cells);
        ASSERT_FALSE(seen[key]) << "key " << key << " twice";
        seen[key] = true;
        at[key] = {x, y, z};
      }
    }
  }
  for (std::uint64_t k = 0; k + 1 < cells; ++k) {
    int distance = 0;
    for (int i = 0; i < 3; ++i) distance += std::abs(static_cast<int>(at[k][i]) - static_cast<int>(at[k + 1][i]));
    ASSERT_EQ(distance, 1) << "bits " << bits << ", key " << k;
  }
}

TEST(HilbertKey, VisitsEveryCellOnceStepByStepOnSmallGrids) {
  for (int bits = 1; bits <= 5; ++bits) expect_hilbert_curve(bits);
}

TEST(HilbertKey, StartsAtTheOriginAndUsesAll63BitsAt21) {
  EXPECT_EQ(hilbert_key({0, 0, 0}, 21), 0u);
  const std::uint32_t top = (1u << 21) - 1;
  std::uint64_t largest = 0;
  for (std::uint32_t x : {0u, top}) {
    for (std::uint32_t y : {0u, top}) {
      for (std::uint32_t z : {0u, top}) largest = std::max(largest, hilbert_key({x, y, z}, 21));
    }
  }
  EXPECT_EQ(largest, (std::uint64_t{1} << 63) - 1);  // the curve ends at a corner
}

}  // namespace
}  // namespace meshswap::gen
