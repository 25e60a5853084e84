#include "swap3d/ring_triangle.hpp"

#include <algorithm>
#include <cstddef>

#include "geometry/predicates.hpp"

namespace meshswap::swap {

std::optional<double> ring_triangle_quality(const RingProblem& p, int i, int j, int k) {
  const auto at = [&](int v) -> const Point& { return p.ring[static_cast<std::size_t>(v)]; };
  const auto tets = new_tets(p.s, p.n, at(i), at(j), at(k));
  for (const auto& t : tets) {
    if (geom::orient3d(t[0].data(), t[1].data(), t[2].data(), t[3].data()) <= 0) return std::nullopt;
  }
  const auto& up = tets[0];
  const auto& down = tets[1];
  const auto wanted = [&](double q) { return !p.must_beat || q > *p.must_beat; };
  const double upper = p.quality(up[0], up[1], up[2], up[3]);
  if (!wanted(upper)) return std::nullopt;
  const double worse = std::min(upper, p.quality(down[0], down[1], down[2], down[3]));
  if (!wanted(worse)) return std::nullopt;
  return worse;
}

}  // namespace meshswap::swap
