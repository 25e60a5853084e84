#include "gen/insertion_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "gen/random_points.hpp"

namespace meshswap::gen {
namespace {

double distance(const std::vector<double>& xyz, std::uint32_t a, std::uint32_t b) {
  double s = 0;
  for (int i = 0; i < 3; ++i) s += (xyz[3 * a + i] - xyz[3 * b + i]) * (xyz[3 * a + i] - xyz[3 * b + i]);
  return std::sqrt(s);
}

class BrioOrder : public testing::Test {
 protected:
  void SetUp() override {
    RandomPoints(11).draw(kPoints, xyz_);
    order_ = brio_order(xyz_);
  }
  static constexpr std::uint32_t kPoints = 4000;
  std::vector<double> xyz_;
  std::vector<std::uint32_t> order_;
};

TEST_F(BrioOrder, IsAPermutation) {
  std::vector<std::uint32_t> sorted = order_;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> identity(kPoints);
  std::iota(identity.begin(), identity.end(), 0u);
  EXPECT_EQ(sorted, identity);
}

// Rounds are blocks of draw order, each 7/8 of the points so far: the last 7/8 of the points
// drawn are inserted last, the 7/64 before them just before.
TEST_F(BrioOrder, LastRoundsAreTheLastSevenEighthsAndSevenSixtyFourthsDrawn) {
  const std::vector<std::uint32_t> last(order_.begin() + kPoints / 8, order_.end());
  const std::vector<std::uint32_t> before(order_.begin() + kPoints / 64, order_.begin() + kPoints / 8);
  EXPECT_EQ(*std::min_element(last.begin(), last.end()), kPoints / 8);
  EXPECT_EQ(*std::min_element(before.begin(), before.end()), kPoints / 64);
  EXPECT_EQ(*std::max_element(before.begin(), before.end()), kPoints / 8 - 1);
}

// Within a round consecutive points are close: the last round's mean step is a small
// fraction of the mean distance between random points in the cube (about 1.32).
TEST_F(BrioOrder, ConsecutivePointsInARoundAreClose) {
  double total = 0;
  for (std::uint32_t k = kPoints / 8; k + 1 < kPoints; ++k) total += distance(xyz_, order_[k], order_[k + 1]);
  EXPECT_LT(total / (kPoints - kPoints / 8 - 1), 0.3);
}

TEST(BrioOrderSizes, EmptyAndTiny) {
  EXPECT_TRUE(brio_order({}).empty());
  EXPECT_EQ(brio_order({0.5, 0.5, 0.5}), (std::vector<std::uint32_t>{0}));
}

}  // namespace
}  // namespace meshswap::gen
