#pragma once
// The position of a value in a small fixed-size array or vector (cell vertices, cell faces,
// an edge's ring), or -1 when it is absent.
#include <cstddef>

namespace meshswap::swap {

template <typename Array, typename T>
int index_in(const Array& items, const T& x) {
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (items[k] == x) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace meshswap::swap
