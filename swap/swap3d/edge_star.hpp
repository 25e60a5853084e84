#pragma once
// The tets around an edge (s, n), as the edge swap needs them.
//
//            n                 Ring r_0 .. r_{N-1}: the tets are (s, n, r_i, r_{i+1}), each
//          / | \               positive, so the ring turns counter-clockwise seen from n.
//   r_0 --/--+--\-- r_2        Closed for an interior edge (N tets, r_N = r_0); open for an
//         \  |  /              edge on the boundary (N-1 tets, r_0 and r_{N-1} on it).
//            s
// The new tets of a ring triangle: see edge_ring.hpp.
#include <array>
#include <cstddef>
#include <span>

#include "support/fixed_vector.hpp"
#include "swap3d/edge_ring.hpp"

namespace meshswap::swap {

/// The longest ring ever walked: past 32 ring vertices nothing is ever swapped (33: an open
/// ring of a boundary edge in 32 tets).
inline constexpr std::size_t kMaxStarRing = 33;
/// The most tets an edge swap may replace (--max-edge-ring's largest value and default).
inline constexpr int kMaxEdgeRing = static_cast<int>(kMaxStarRing) - 1;

template <typename Vertex, typename Cell, typename Face>
struct EdgeStar {
  Vertex s, n;
  FixedVector<Vertex, kMaxStarRing> ring;
  FixedVector<Cell, kMaxStarRing> cells;       ///< cells[i] = (s, n, r_i, r_{i+1})
  FixedVector<Face, kMaxStarRing> ring_faces;  ///< ring_faces[i] = (s, n, r_i)
  bool closed = true;
};

/// The new tets of a ring swap: two per ring triangle, at most kMaxStarRing - 2 triangles.
template <typename Vertex>
using RingTets = FixedVector<std::array<Vertex, 4>, 2 * (kMaxStarRing - 2)>;

/// New tets for the given ring triangles (edge_ring.hpp's new_tets for each).
template <typename Vertex>
RingTets<Vertex> ring_tets(const Vertex& s, const Vertex& n, std::span<const Vertex> ring,
                           std::span<const std::array<int, 3>> triangles) {
  RingTets<Vertex> out;
  for (const auto& t : triangles) {
    for (const auto& tet : new_tets(s, n, ring[static_cast<std::size_t>(t[0])], ring[static_cast<std::size_t>(t[1])],
                                    ring[static_cast<std::size_t>(t[2])])) {
      out.push_back(tet);
    }
  }
  return out;
}

}  // namespace meshswap::swap
