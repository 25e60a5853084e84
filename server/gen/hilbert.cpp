#include "gen/hilbert.hpp"

#include <cassert>

namespace meshswap::gen {
namespace {

// Skilling's formulation ("Programming the Hilbert curve", 2004): the key's bits, read three at
// a time from the top, are the "transposed" coordinates. From the top level down, each level's
// bit either reflects the lower bits of axis 0 or exchanges them with axis i; this undoes the
// rotations and reflections that the curve applies to its sub-cubes.
void undo_rotations(std::array<std::uint32_t, 3>& x, int bits) {
  for (std::uint32_t q = std::uint32_t{1} << (bits - 1); q > 1; q >>= 1) {
    const std::uint32_t low = q - 1;
    for (auto& xi : x) {
      if (xi & q) {
        x[0] ^= low;
      } else {
        const std::uint32_t t = (x[0] ^ xi) & low;
        x[0] ^= t;
        xi ^= t;
      }
    }
  }
}

// Then the transposed coordinates are Gray-decoded into curve position bits.
void gray_encode(std::array<std::uint32_t, 3>& x, int bits) {
  x[1] ^= x[0];
  x[2] ^= x[1];
  std::uint32_t t = 0;
  for (std::uint32_t q = std::uint32_t{1} << (bits - 1); q > 1; q >>= 1) {
    if (x[2] & q) t ^= q - 1;
  }
  for (auto& xi : x) xi ^= t;
}

// Bit b of the key's 3-bit digit at level j is bit j of x[b]; x[0] is the most significant.
std::uint64_t interleave(const std::array<std::uint32_t, 3>& x, int bits) {
  std::uint64_t key = 0;
  for (int j = bits - 1; j >= 0; --j) {
    for (const auto xi : x) key = (key << 1) | ((xi >> j) & 1u);
  }
  return key;
}

}  // namespace

std::uint64_t hilbert_key(std::array<std::uint32_t, 3> cell, int bits) {
  assert(bits >= 1 && bits <= 21);
  undo_rotations(cell, bits);
  gray_encode(cell, bits);
  return interleave(cell, bits);
}

}  // namespace meshswap::gen
