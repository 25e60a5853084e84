#include "swap3d/ring_dp.hpp"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace meshswap::swap {
namespace {

// Sub-polygon (i, j), i < j: the ring vertices r_i .. r_j, closed by the edge (i, j). Any
// triangulation of it holds exactly one triangle on that edge, (i, k, j) with i < k < j,
// and triangulates (i, k) and (k, j) beside it. (0, N - 1) is the whole ring.
//
//          r_k
//         /   \            (i, i + 1) is a ring edge: the empty triangulation, worst +inf.
//   r_{i+1}     r_{j-1}
//       |  (i,k,j) |
//      r_i ------- r_j

template <typename T>
class PairGrid {
 public:
  explicit PairGrid(int n) : n_(n), cells_(static_cast<std::size_t>(n * n)) {}
  T& operator()(int i, int j) { return cells_[index(i, j)]; }
  const T& operator()(int i, int j) const { return cells_[index(i, j)]; }

 private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(i * n_ + j); }
  int n_;
  std::vector<T> cells_;
};

/// ring_triangle_quality, evaluated at most once per triangle.
class TriangleCache {
 public:
  explicit TriangleCache(const RingProblem& p) : p_(p), n_(p.size()), done_(cube(n_)), q_(cube(n_)) {}
  std::optional<double> operator()(int i, int k, int j) {
    const auto at = static_cast<std::size_t>((i * n_ + k) * n_ + j);
    if (!done_[at]) {
      q_[at] = ring_triangle_quality(p_, i, k, j);
      done_[at] = true;
    }
    return q_[at];
  }

 private:
  static std::size_t cube(int n) { return static_cast<std::size_t>(n * n * n); }
  const RingProblem& p_;
  int n_;
  std::vector<bool> done_;
  std::vector<std::optional<double>> q_;
};

// Two phases, because the tie rule is not local to a sub-polygon: when the worst triangle
// lies elsewhere, a sub-triangulation below the sub-polygon's own best can still be the one
// the rule wants. Phase 1 finds the optimum; phase 2 picks, among the triangulations whose
// triangles all reach it (exactly the optimal ones), the lexicographically smallest.

/// Phase 1: the largest worst quality over the valid triangulations of the ring.
/// best(i, j): the same for sub-polygon (i, j); std::nullopt when it has none.
std::optional<double> max_min_worst(int n, TriangleCache& tri) {
  PairGrid<std::optional<double>> best(n);
  for (int i = 0; i + 1 < n; ++i) best(i, i + 1) = std::numeric_limits<double>::infinity();
  for (int len = 2; len < n; ++len) {
    for (int i = 0, j = len; j < n; ++i, ++j) {
      for (int k = i + 1; k < j; ++k) {
        if (!best(i, k) || !best(k, j)) continue;
        const auto t = tri(i, k, j);
        if (!t) continue;
        const double w = std::min({*t, *best(i, k), *best(k, j)});
        if (!best(i, j) || w > *best(i, j)) best(i, j) = w;
      }
    }
  }
  return best(0, n - 1);
}

/// Phase 2's choice for sub-polygon (i, j): among its triangulations by triangles of quality
/// >= the optimum, the lexicographically smallest sorted triangle list.
///
/// Why a sub-polygon's choice is enough: for sets of equal size, the sorted lists compare as
/// "the set holding the smallest element of the symmetric difference is smaller", so the
/// disjoint parts (i, k, j), (i, k), (k, j) are each best taken smallest. Between apexes k:
/// the triangles holding r_i are the smallest ones, (i, v_1, v_2), (i, v_2, v_3), ..., with
/// v_1 = i + 1 < v_2 < ... = j the fan of r_i, so the fans decide, and a fan compares like
/// its bit set by the same symmetric-difference rule.
struct LexChoice {
  bool feasible = false;
  int apex = -1;          // k of the triangle (i, k, j)
  std::uint64_t fan = 0;  // bit v set: r_v is joined to r_i
};

bool precedes(std::uint64_t fan, std::uint64_t other) {
  const std::uint64_t diff = fan ^ other;
  return (fan & diff & (~diff + 1)) != 0;  // the lowest differing bit is fan's
}

/// Phase 2 over all sub-polygons; the triangles it reads were all evaluated in phase 1.
PairGrid<LexChoice> lex_smallest(int n, TriangleCache& tri, double optimum) {
  PairGrid<LexChoice> lex(n);
  for (int i = 0; i + 1 < n; ++i) lex(i, i + 1) = {true, -1, std::uint64_t{1} << (i + 1)};
  for (int len = 2; len < n; ++len) {
    for (int i = 0, j = len; j < n; ++i, ++j) {
      LexChoice& here = lex(i, j);
      for (int k = i + 1; k < j; ++k) {
        if (!lex(i, k).feasible || !lex(k, j).feasible) continue;
        const auto t = tri(i, k, j);
        if (!t || *t < optimum) continue;
        const std::uint64_t fan = lex(i, k).fan | (std::uint64_t{1} << j);
        if (!here.feasible || precedes(fan, here.fan)) here = {true, k, fan};
      }
    }
  }
  return lex;
}

void collect(const PairGrid<LexChoice>& lex, int i, int j, std::vector<std::array<int, 3>>& out) {
  if (j - i < 2) return;
  const int k = lex(i, j).apex;
  out.push_back({i, k, j});
  collect(lex, i, k, out);
  collect(lex, k, j, out);
}

}  // namespace

std::optional<RingChoice> best_by_dynamic_programming(const RingProblem& p) {
  const int n = p.size();
  assert(n >= 3 && n <= kMaxDpRing);
  TriangleCache tri(p);
  const auto optimum = max_min_worst(n, tri);
  if (!optimum) return std::nullopt;
  const auto lex = lex_smallest(n, tri, *optimum);
  assert(lex(0, n - 1).feasible);
  RingChoice out{{}, *optimum};
  collect(lex, 0, n - 1, out.triangles);
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

}  // namespace meshswap::swap
