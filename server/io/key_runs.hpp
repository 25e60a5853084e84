#pragma once
// A vector (any allocator) sorted by a `key` member: finding a key, walking runs of equal keys (internal to io/).
#include <algorithm>
#include <cstddef>
#include <vector>

#include "io/key_order.hpp"

namespace meshswap::io::detail {

/// The first entry of `sorted` (by its .key) whose key is `key`, or sorted.end().
template <class Sorted, class Key>
typename Sorted::const_iterator first_of_key(const Sorted& sorted, const Key& key) {
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), key,
                                   [](const typename Sorted::value_type& e, const Key& k) { return compare_keys(e.key, k) < 0; });
  return it != sorted.end() && same_key(it->key, key) ? it : sorted.end();
}

/// Calls f(first, last) for each maximal run [first, last) of equal .key in sorted.
template <class Sorted, class F>
void for_each_key_run(const Sorted& sorted, F&& f) {
  std::size_t i = 0;
  while (i < sorted.size()) {
    std::size_t j = i + 1;
    while (j < sorted.size() && same_key(sorted[j].key, sorted[i].key)) ++j;
    f(i, j);
    i = j;
  }
}

}  // namespace meshswap::io::detail
