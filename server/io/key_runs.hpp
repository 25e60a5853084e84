#pragma once
// Walking a vector sorted by a `key` member in runs of equal keys (internal to io/).
#include <cstddef>
#include <vector>

#include "io/key_order.hpp"

namespace meshswap::io::detail {

/// Calls f(first, last) for each maximal run [first, last) of equal .key in sorted.
template <class Entry, class F>
void for_each_key_run(const std::vector<Entry>& sorted, F&& f) {
  std::size_t i = 0;
  while (i < sorted.size()) {
    std::size_t j = i + 1;
    while (j < sorted.size() && same_key(sorted[j].key, sorted[i].key)) ++j;
    f(i, j);
    i = j;
  }
}

}  // namespace meshswap::io::detail
