#pragma once
// The order of sorted-vertex keys (facets, ridges), compared inline: std::array's == goes
// through memcmp, which dominated sorting the millions of keys of a large mesh (internal to io/).
#include <array>
#include <cstddef>
#include <cstdint>

namespace meshswap::io::detail {

/// Lexicographic three-way comparison: negative, zero or positive.
template <std::size_t N>
int compare_keys(const std::array<std::uint32_t, N>& a, const std::array<std::uint32_t, N>& b) {
  for (std::size_t i = 0; i < N; ++i) {
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  }
  return 0;
}

template <std::size_t N>
bool same_key(const std::array<std::uint32_t, N>& a, const std::array<std::uint32_t, N>& b) {
  return compare_keys(a, b) == 0;
}

/// Entries by key, then by a second value (their cell or facet): a strict weak order.
template <std::size_t N, typename Tie>
bool key_then_less(const std::array<std::uint32_t, N>& a, Tie a_tie, const std::array<std::uint32_t, N>& b, Tie b_tie) {
  const int c = compare_keys(a, b);
  return c != 0 ? c < 0 : a_tie < b_tie;
}

}  // namespace meshswap::io::detail
