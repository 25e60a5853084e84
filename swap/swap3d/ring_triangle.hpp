#pragma once
// One candidate ring triangle of the edge swap, judged by its two new tets (edge_ring.hpp).
#include <optional>
#include <span>

#include "swap3d/edge_ring.hpp"

namespace meshswap::swap {

/// The arguments of best_ring_triangulation, not owned.
struct RingProblem {
  const Point& s;
  const Point& n;
  std::span<const Point> ring;
  const TetQuality& quality;

  int size() const { return static_cast<int>(ring.size()); }
};

/// The worse quality of the two new tets of the ring triangle (i, j, k), i < j < k;
/// std::nullopt when either is not strictly positive (then `quality` is not called).
std::optional<double> ring_triangle_quality(const RingProblem& p, int i, int j, int k);

}  // namespace meshswap::swap
