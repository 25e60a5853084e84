#pragma once
// The edge swap's choice of configuration: which triangulation of the ring around an interior
// edge (s, n) replaces the N tets around it by 2N - 4 new ones.
//
//   side view                           seen from n, looking down the edge towards s
//
//            n                                 r_2 -------- r_1
//          / | \                              /              \   the ring turns
//         /  |  \                          r_3     (n, s)     r_0  counter-clockwise
//   r_i -/---+---\- r_{i+1}                   \              /    seen from n: every old
//        \   |   /                            r_4 -- ... -- r_{N-1} tet (s, n, r_i, r_{i+1})
//         \  |  /                                                  is positive
//          \ | /                                                   (r_N = r_0)
//            s
//
// A triangulation of the ring polygon r_0 .. r_{N-1} (N - 2 triangles, each (i, j, k) with
// i < j < k, so counter-clockwise seen from n) joins every ring triangle to both apexes:
//
//     (r_i, r_j, r_k, n)   above the triangle      both positive (geom::orient3d > 0)
//     (r_i, r_k, r_j, s)   below it                exactly when the configuration is valid
//
// (new_tets() below spells this order; ring_tets() of swap3d/edge_star.hpp follows it.)
// Whatever the triangulation, the signed volumes of the new tets sum to those of the old.
#include <array>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace meshswap::swap {

using Point = std::array<double, 3>;

/// Quality of a positively oriented tet; LARGER IS BETTER (callers negate minimized
/// measures). Must be deterministic and never NaN: ties are decided on exact equality.
using TetQuality = std::function<double(const Point&, const Point&, const Point&, const Point&)>;

/// The two new tets of the ring triangle (ri, rj, rk), i < j < k: above (apex n), below (apex s).
template <typename V>
std::array<std::array<V, 4>, 2> new_tets(const V& s, const V& n, const V& ri, const V& rj, const V& rk) {
  return {{{ri, rj, rk, n}, {ri, rk, rj, s}}};
}

struct RingChoice {
  /// The N - 2 ring triangles, indices into the ring, each ascending (i < j < k), the list
  /// sorted lexicographically.
  std::vector<std::array<int, 3>> triangles;
  double worst;  ///< min quality over the 2N - 4 new tets
};

/// table: every triangulation of the N-gon scored from the 2·C(N, 3) candidate tets, each
/// evaluated once (the paper's Table I); N in [3, 7].
/// dynamic_programming: Klincsek's O(N^3) max-min over sub-polygons; N in [3, 33].
enum class RingMethod { table, dynamic_programming };

/// The valid triangulation (every new tet strictly positive, exact orient3d) that maximizes
/// the worst new-tet quality; std::nullopt when none is valid.
///
/// must_beat: only triangulations whose worst quality is above it are wanted (a swap must
/// beat the old tets' worst); std::nullopt when there is none. The answer, when there is one,
/// is the same as without it, but candidates at or below it end the search of every
/// triangulation holding them, so fewer are evaluated.
///
/// Tie rule (both methods, so they always return the same choice): among triangulations with
/// exactly equal worst quality, the one whose sorted triangle list is lexicographically
/// smallest.
///
/// `quality` is called only on positive tets, at most twice per candidate ring triangle
/// (i, j, k) whose two tets are both positive, and at most once per triangle. With no
/// must_beat, table calls it for all such triangles (2·C(N, 3) times when all are),
/// dynamic_programming only for those it reaches.
///
/// Preconditions: the ring convention above (every old tet positive). Throws
/// std::invalid_argument for an N outside the method's range or an empty `quality`.
std::optional<RingChoice> best_ring_triangulation(const Point& s, const Point& n, std::span<const Point> ring,
                                                  const TetQuality& quality, RingMethod method,
                                                  std::optional<double> must_beat = std::nullopt);

}  // namespace meshswap::swap
