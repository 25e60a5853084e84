// Coordinates: borrowed values are read in place and never written; the first change copies
// them, and from then on they are owned.
#include <gtest/gtest.h>

#include <array>
#include <span>
#include <vector>

#include "support/coordinates.hpp"

namespace meshswap::swap {
namespace {

constexpr std::array<double, 6> kLent = {0, 1, 2, 3, 4, 5};

TEST(Coordinates, ABorrowIsReadInPlace) {
  const Coordinates c = Coordinates::borrowed(kLent);
  EXPECT_TRUE(c.is_borrowed());
  EXPECT_EQ(c.data(), kLent.data());
  EXPECT_EQ(c.size(), 6u);
  EXPECT_EQ(&c[4], &kLent[4]);
  EXPECT_EQ(std::span<const double>(c).data(), kLent.data());
}

TEST(Coordinates, AChangeCopiesTheBorrowFirstAndLeavesTheLenderAlone) {
  std::vector<double> lent(kLent.begin(), kLent.end());
  Coordinates c = Coordinates::borrowed(lent);
  c[0] = 7;
  EXPECT_FALSE(c.is_borrowed());
  EXPECT_NE(c.data(), lent.data());
  EXPECT_EQ(lent[0], 0.0) << "the lender's array is never written";
  EXPECT_EQ(c[0], 7.0);
  EXPECT_EQ(c[5], 5.0);

  Coordinates grown = Coordinates::borrowed(lent);
  grown.insert(grown.end(), {6, 7, 8});
  EXPECT_EQ(grown.size(), 9u);
  EXPECT_EQ(grown[8], 8.0);
  EXPECT_EQ(lent.size(), 6u);
}

TEST(Coordinates, ReservingOrResizingToTheBorrowedSizeCopiesNothing) {
  Coordinates c = Coordinates::borrowed(kLent);
  c.reserve(6);
  c.reserve(3);
  c.resize(6);
  EXPECT_TRUE(c.is_borrowed());
  EXPECT_EQ(c.data(), kLent.data());
  c.reserve(9);
  EXPECT_FALSE(c.is_borrowed());
  EXPECT_EQ(c, (Coordinates{0, 1, 2, 3, 4, 5}));
}

TEST(Coordinates, AMoveCarriesTheBorrowOnAndACopyOwns) {
  Coordinates c = Coordinates::borrowed(kLent);
  Coordinates moved = std::move(c);
  EXPECT_EQ(moved.data(), kLent.data());
  EXPECT_TRUE(moved.is_borrowed());
  EXPECT_TRUE(c.empty());  // NOLINT: the moved-from state is specified: empty and owned
  EXPECT_FALSE(c.is_borrowed());
  const Coordinates copy = moved;
  EXPECT_FALSE(copy.is_borrowed());
  EXPECT_NE(copy.data(), kLent.data());
  EXPECT_EQ(copy, moved);
}

TEST(Coordinates, OwnedValuesKeepTheirAddressThroughAMove) {
  LargeVector<double> v(kLent.begin(), kLent.end());
  const double* at = v.data();
  Coordinates c(std::move(v));
  Coordinates moved = std::move(c);
  EXPECT_EQ(moved.data(), at);
  moved.push_back(6);
  EXPECT_EQ(moved.size(), 7u);
  EXPECT_EQ(moved[6], 6.0);
}

TEST(Coordinates, AssigningFromItsOwnValuesKeepsThem) {
  Coordinates c{1, 2, 3};
  c.assign(c.begin() + 1, c.end());
  EXPECT_EQ(c, (Coordinates{2, 3}));
}

}  // namespace
}  // namespace meshswap::swap
