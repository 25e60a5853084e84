#include "gen/random_points.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace meshswap::gen {
namespace {

TEST(CoordinateFromBits, ExtremesAreOneUlpStepInsideTheOpenInterval) {
  EXPECT_EQ(coordinate_from_bits(0), -1.0 + 0x1p-52);
  EXPECT_EQ(coordinate_from_bits(~std::uint64_t{0}), 1.0 - 0x1p-52);
  EXPECT_EQ(coordinate_from_bits(std::uint64_t{1} << 63), 0x1p-52);  // u = 2^51
}

TEST(CoordinateFromBits, OnlyTheTop52BitsCount) {
  EXPECT_EQ(coordinate_from_bits(0xFFFull), coordinate_from_bits(0));
  EXPECT_NE(coordinate_from_bits(0x1000ull), coordinate_from_bits(0));
}

TEST(CoordinateFromBits, IsAnOddMultipleOfTwoToTheMinus52) {
  for (const std::uint64_t bits : {0x123456789ABCDEFull, 0xFEDCBA9876543210ull, 42ull << 20}) {
    const double scaled = coordinate_from_bits(bits) * 0x1p52;
    EXPECT_EQ(scaled, std::floor(scaled));
    EXPECT_EQ(std::fmod(std::abs(scaled), 2.0), 1.0);
  }
}

// The standard fixes the 10000th output of a default-seeded std::mt19937_64
// ([rand.predef]): 9981545732273789042.
TEST(RandomPoints, DrawsThreeCoordinatesPerPointFromMt19937_64InOrder) {
  RandomPoints source(std::mt19937_64::default_seed);
  std::vector<double> xyz;
  source.draw(3334, xyz);
  ASSERT_EQ(xyz.size(), 10002u);
  EXPECT_EQ(xyz[9999], coordinate_from_bits(9981545732273789042ull));
  for (const double x : xyz) ASSERT_TRUE(x > -1 && x < 1);
}

}  // namespace
}  // namespace meshswap::gen
