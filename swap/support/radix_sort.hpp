#pragma once
// Kept over std::sort and Boost's spreadsort: bench_support sorts 2^20 pairs in 25 ms against 97 and 72.
// sort_by_key: a stable sort of (key, payload) pairs by a double key, least significant byte
// first (LSD radix, 8 passes of 256 buckets, the passes where every key has the same byte
// skipped). Stable, so equal keys keep their input order: for pairs whose payloads rise in
// input order, the result is std::sort's by (key, payload). O(n) against std::sort's
// O(n log n) comparisons, for the worst-first queue's start of every pass.
#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace meshswap::swap {

inline constexpr std::uint64_t kSignBit = std::uint64_t{1} << 63;

/// An unsigned integer ordered as the double is (no NaN); -0.0 and 0.0 give the same one.
inline std::uint64_t ordered_bits(double x) {
  assert(!std::isnan(x));
  const auto bits = std::bit_cast<std::uint64_t>(x + 0.0);  // -0.0 + 0.0 is +0.0
  return (bits & kSignBit) ? ~bits : (bits | kSignBit);
}

/// ordered_bits' inverse (-0.0 comes back as 0.0).
inline double from_ordered_bits(std::uint64_t bits) {
  return std::bit_cast<double>((bits & kSignBit) ? (bits & ~kSignBit) : ~bits);
}

/// Sorts items in place; `scratch` is resized to items.size() and serves as the second
/// array the passes move the items between (the key bits are recomputed each pass).
template <typename Payload, typename Allocator>
void sort_by_key(std::span<std::pair<double, Payload>> items,
                 std::vector<std::pair<double, Payload>, Allocator>& scratch) {
  constexpr int kBytes = 8;
  const auto byte_of = [](const std::pair<double, Payload>& item, int b) {
    return static_cast<std::size_t>((ordered_bits(item.first) >> (8 * b)) & 0xff);
  };
  std::array<std::array<std::size_t, 256>, kBytes> counts{};
  for (const auto& item : items) {
    const std::uint64_t bits = ordered_bits(item.first);
    for (int b = 0; b < kBytes; ++b) ++counts[static_cast<std::size_t>(b)][(bits >> (8 * b)) & 0xff];
  }
  std::span<std::pair<double, Payload>> from = items;
  for (int b = 0; b < kBytes; ++b) {
    auto& count = counts[static_cast<std::size_t>(b)];
    if (items.empty() || count[byte_of(from[0], b)] == items.size()) continue;  // all in one bucket
    std::size_t start = 0;
    for (auto& c : count) start += std::exchange(c, start);  // now: each bucket's first place
    scratch.resize(items.size());
    const std::span<std::pair<double, Payload>> to =
        from.data() == items.data() ? std::span<std::pair<double, Payload>>(scratch) : items;
    for (const auto& item : from) to[count[byte_of(item, b)]++] = item;
    from = to;
  }
  if (from.data() != items.data()) std::copy(from.begin(), from.end(), items.begin());
}

/// One extra array of items is the only memory it takes.
template <typename Payload, typename Allocator>
void sort_by_key(std::vector<std::pair<double, Payload>, Allocator>& items) {
  std::vector<std::pair<double, Payload>, Allocator> scratch;
  sort_by_key(std::span<std::pair<double, Payload>>(items), scratch);
}

}  // namespace meshswap::swap
