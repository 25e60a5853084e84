#pragma once
// The parity of a permutation of 0..3: a positive tet (v_0, v_1, v_2, v_3) stays positive
// under an even permutation of its vertices and turns negative under an odd one, so the
// orientation of a reordering of a cell's vertices is known without a predicate.
#include <array>

namespace meshswap::swap {

/// p: a permutation of 0, 1, 2, 3. True when it has an even number of inversions.
inline bool is_even_permutation(const std::array<int, 4>& p) {
  int inversions = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) inversions += p[static_cast<std::size_t>(i)] > p[static_cast<std::size_t>(j)];
  }
  return inversions % 2 == 0;
}

}  // namespace meshswap::swap
