#pragma once
// Uniform random points in the open cube (-1,1)^3, the same on every platform: the bits come
// from std::mt19937_64 (fully specified by the standard) and are turned into doubles by exact
// integer arithmetic, never by std::uniform_real_distribution (implementation-defined).
#include <cstdint>
#include <random>
#include <vector>

namespace meshswap::gen {

/// One coordinate from 64 random bits: the top 52 bits u give (2u + 1 - 2^52) / 2^52, an odd
/// multiple of 2^-52 strictly inside (-1, 1). Every step is exact in IEEE double.
double coordinate_from_bits(std::uint64_t bits);

/// Draws points from one engine, three coordinates (x, y, z) per point, in draw order.
class RandomPoints {
 public:
  explicit RandomPoints(std::uint64_t seed) : engine_(seed) {}

  /// Appends `count` points (3 * count doubles) to `xyz`.
  void draw(std::size_t count, std::vector<double>& xyz);

 private:
  std::mt19937_64 engine_;
};

}  // namespace meshswap::gen
