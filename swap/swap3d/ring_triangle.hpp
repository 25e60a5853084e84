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
  std::optional<double> must_beat;  ///< a candidate at or below it is of no use (best_ring_triangulation)

  int size() const { return static_cast<int>(ring.size()); }
};

/// The worse quality of the two new tets of the ring triangle (i, j, k), i < j < k;
/// std::nullopt when either is not strictly positive (then `quality` is not called) or when
/// there is a p.must_beat and it is not above it (then the lower tet's quality is not asked for once the
/// upper one is not).
std::optional<double> ring_triangle_quality(const RingProblem& p, int i, int j, int k);

}  // namespace meshswap::swap
