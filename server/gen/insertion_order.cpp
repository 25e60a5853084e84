#include "gen/insertion_order.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

#include "gen/hilbert.hpp"

namespace meshswap::gen {
namespace {

constexpr int kBits = 21;                // 3 * 21 = 63 key bits
constexpr std::size_t kGrowth = 8;       // a round is 1 - 1/kGrowth of the points so far
constexpr std::size_t kFirstRound = 64;  // the first round takes at most this many points

// x in (-1, 1) -> cell floor((x + 1) 2^20) in [0, 2^21); for the odd multiples of 2^-52 that
// RandomPoints draws, x + 1 and the product are exact.
std::uint32_t grid_cell(double x) {
  const double scaled = (x + 1.0) * 0x1p20;
  return static_cast<std::uint32_t>(std::clamp(scaled, 0.0, 0x1p21 - 1.0));
}

std::uint64_t point_key(const double* p) {
  return hilbert_key({grid_cell(p[0]), grid_cell(p[1]), grid_cell(p[2])}, kBits);
}

// Round boundaries, first round first: ..., [n/64, n/8), [n/8, n).
std::vector<std::pair<std::size_t, std::size_t>> rounds(std::size_t n) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t hi = n; hi > 0;) {
    const std::size_t lo = hi <= kFirstRound ? 0 : hi / kGrowth;
    out.emplace_back(lo, hi);
    hi = lo;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

void sort_round(const std::vector<double>& xyz, std::size_t lo, std::size_t hi, bool reversed,
                std::vector<std::uint32_t>& order) {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
  keyed.reserve(hi - lo);
  for (std::size_t i = lo; i < hi; ++i) {
    keyed.emplace_back(point_key(&xyz[3 * i]), static_cast<std::uint32_t>(i));
  }
  std::sort(keyed.begin(), keyed.end());
  if (reversed) std::reverse(keyed.begin(), keyed.end());
  for (const auto& [key, index] : keyed) order.push_back(index);
}

}  // namespace

std::vector<std::uint32_t> brio_order(const std::vector<double>& xyz) {
  std::vector<std::uint32_t> order;
  order.reserve(xyz.size() / 3);
  bool reversed = false;
  for (const auto& [lo, hi] : rounds(xyz.size() / 3)) {
    sort_round(xyz, lo, hi, reversed, order);
    reversed = !reversed;
  }
  return order;
}

}  // namespace meshswap::gen
