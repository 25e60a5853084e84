#include "gen/random_points.hpp"

namespace meshswap::gen {

double coordinate_from_bits(std::uint64_t bits) {
  constexpr std::int64_t two_52 = std::int64_t{1} << 52;
  const auto u = static_cast<std::int64_t>(bits >> 12);  // 0 <= u < 2^52
  const std::int64_t odd = 2 * u + 1 - two_52;           // odd, |odd| < 2^52: exact as double
  return static_cast<double>(odd) * 0x1p-52;
}

void RandomPoints::draw(std::size_t count, std::vector<double>& xyz) {
  xyz.reserve(xyz.size() + 3 * count);
  for (std::size_t i = 0; i < 3 * count; ++i) xyz.push_back(coordinate_from_bits(engine_()));
}

}  // namespace meshswap::gen
