// FixedVector (swap/support/fixed_vector.hpp): the live elements in order through push_back
// and push_front, copies that carry the live elements only, and the span the kernels read.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "support/fixed_vector.hpp"

namespace meshswap::swap {
namespace {

using Ring = FixedVector<std::uint32_t, 8>;

std::vector<std::uint32_t> items_of(std::span<const std::uint32_t> s) { return {s.begin(), s.end()}; }

TEST(FixedVector, PushBackAndPushFrontKeepTheOrderTheyDraw) {
  Ring ring;
  EXPECT_EQ(ring.size(), 0u);
  ring.push_back(2);
  ring.push_back(3);
  ring.push_front(1);  // as the edge walk closes a ring from its other side
  ring.push_front(0);
  EXPECT_EQ(items_of(ring), (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(ring.front(), 0u);
  EXPECT_EQ(ring.back(), 3u);
}

TEST(FixedVector, ACopyHasTheLiveElementsAndAnAssignmentReplacesThemAll) {
  Ring a;
  for (std::uint32_t i = 0; i < Ring::capacity(); ++i) a.push_back(10 + i);
  Ring b;
  b.push_back(7);
  const Ring copy(b);
  EXPECT_EQ(items_of(copy), (std::vector<std::uint32_t>{7}));
  a = b;  // a full one takes a shorter one's elements, and its size
  EXPECT_EQ(items_of(a), (std::vector<std::uint32_t>{7}));
  a.push_back(8);
  EXPECT_EQ(items_of(a), (std::vector<std::uint32_t>{7, 8}));
  EXPECT_EQ(items_of(b), (std::vector<std::uint32_t>{7}));  // the source is untouched
}

TEST(FixedVector, ASpanOfItReadsTheLiveElementsInPlace) {
  FixedVector<std::array<double, 3>, 4> points;
  points.push_back({1, 2, 3});
  points.push_back({4, 5, 6});
  const std::span<const std::array<double, 3>> s = points;
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.data(), &points[0]);
  EXPECT_EQ(s[1][2], 6.0);
}

}  // namespace
}  // namespace meshswap::swap
