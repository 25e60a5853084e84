#pragma once
// The 3D Hilbert curve as a key: cells of a 2^bits grid, numbered along the curve, so that
// cells with consecutive keys share a face. Sorting points by key gives a spatially coherent
// order (consecutive points are close), which keeps point-location walks short.
#include <array>
#include <cstdint>

namespace meshswap::gen {

/// Position along the Hilbert curve of the grid cell `cell` (each coordinate < 2^bits),
/// 0 <= key < 2^(3 bits). Requires 1 <= bits <= 21.
std::uint64_t hilbert_key(std::array<std::uint32_t, 3> cell, int bits);

}  // namespace meshswap::gen
