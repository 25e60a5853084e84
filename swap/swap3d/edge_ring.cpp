#include "swap3d/edge_ring.hpp"

#include <stdexcept>
#include <string>

#include "swap3d/ring_dp.hpp"
#include "swap3d/ring_tables.hpp"
#include "swap3d/ring_triangle.hpp"

namespace meshswap::swap {
namespace {

void check_arguments(std::size_t size, const TetQuality& quality, RingMethod method) {
  const bool table = method == RingMethod::table;
  const std::size_t largest = table ? kMaxTableRing : kMaxDpRing;
  if (size < kMinRing || size > largest) {
    throw std::invalid_argument("best_ring_triangulation: the " + std::string(table ? "table" : "dynamic_programming") +
                                " method takes rings of " + std::to_string(kMinRing) + " to " +
                                std::to_string(largest) + " vertices, not " + std::to_string(size));
  }
  if (!quality) throw std::invalid_argument("best_ring_triangulation: empty quality function");
}

}  // namespace

std::optional<RingChoice> best_ring_triangulation(const Point& s, const Point& n, std::span<const Point> ring,
                                                  const TetQuality& quality, RingMethod method,
                                                  std::optional<double> must_beat) {
  check_arguments(ring.size(), quality, method);
  const RingProblem p{s, n, ring, quality, must_beat};
  return method == RingMethod::table ? best_by_table(p) : best_by_dynamic_programming(p);
}

}  // namespace meshswap::swap
