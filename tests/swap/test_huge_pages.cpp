// HugePageAllocator: large blocks aligned to a huge page, small ones from operator new, and
// vectors that keep their values as they grow from one kind to the other.
#include <gtest/gtest.h>

#include <cstdint>

#include "support/huge_pages.hpp"

namespace meshswap::swap {
namespace {

TEST(HugePageAllocator, ALargeBlockStartsOnAHugePage) {
  HugePageAllocator<double> allocator;
  const std::size_t n = 3 * kHugePage / sizeof(double) + 5;  // not a whole number of pages
  double* p = allocator.allocate(n);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % kHugePage, 0u);
  p[0] = 1.0;
  p[n - 1] = 2.0;  // the whole block is usable
  EXPECT_EQ(p[0] + p[n - 1], 3.0);
  allocator.deallocate(p, n);
}

TEST(HugePageAllocator, ASmallBlockIsUsable) {
  HugePageAllocator<std::uint32_t> allocator;
  std::uint32_t* p = allocator.allocate(10);
  for (std::uint32_t i = 0; i < 10; ++i) p[i] = i;
  EXPECT_EQ(p[9], 9u);
  allocator.deallocate(p, 10);
}

TEST(HugePageAllocator, AnImpossibleCountThrows) {
  HugePageAllocator<double> allocator;
  EXPECT_THROW(allocator.allocate(static_cast<std::size_t>(-1) / 4), std::bad_array_new_length);
}

// From a few elements to several huge pages and back: the values survive each reallocation
// across the small/large threshold.
TEST(HugePageAllocator, AVectorGrowsAndShrinksAcrossTheThreshold) {
  LargeVector<std::uint32_t> v;
  const std::uint32_t n = 3 * kHugePage / sizeof(std::uint32_t);
  for (std::uint32_t i = 0; i < n; ++i) v.push_back(i * 7);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % kHugePage, 0u);
  v.resize(100);
  v.shrink_to_fit();
  ASSERT_EQ(v.size(), 100u);
  for (std::uint32_t i = 0; i < 100; ++i) ASSERT_EQ(v[i], i * 7);
}

}  // namespace
}  // namespace meshswap::swap
