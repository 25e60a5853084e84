#pragma once
// The paper's Table I: every triangulation of the ring polygon for N = 3 .. 7, written over
// the C(N, 3) candidate ring triangles so that each candidate is evaluated at most once
// (when a triangulation still in the running first needs it).
//
//     N                  3   4   5   6   7
//     triangulations     1   2   5  14  42     (Catalan numbers C_{N-2})
//     candidates         1   4  10  20  35     (C(N, 3); twice as many candidate tets)
//     canonical shapes   1   1   1   3   4     (up to rotation and reflection of the ring)
#include <array>
#include <optional>
#include <vector>

#include "swap3d/edge_ring.hpp"
#include "swap3d/ring_triangle.hpp"

namespace meshswap::swap {

inline constexpr int kMinRing = 3;
inline constexpr int kMaxTableRing = 7;

struct RingTable {
  /// Every (i, j, k) with 0 <= i < j < k < N, in lexicographic order.
  std::vector<std::array<int, 3>> triangles;
  /// Each triangulation as its N - 2 indices into `triangles`, ascending; the list in
  /// lexicographic order, which is the order of the sorted triangle lists (the tie rule's).
  std::vector<std::vector<int>> triangulations;
};

/// Built on first use, once (thread-safe). Precondition: kMinRing <= n <= kMaxTableRing.
const RingTable& ring_table(int n);

/// best_ring_triangulation's table method. Precondition: the ring size is in the table.
std::optional<RingChoice> best_by_table(const RingProblem& p);

}  // namespace meshswap::swap
