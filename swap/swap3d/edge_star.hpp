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
#include <optional>
#include <vector>

#include "swap3d/edge_ring.hpp"

namespace meshswap::swap {

template <typename Vertex, typename Cell, typename Face>
struct EdgeStar {
  Vertex s, n;
  std::vector<Vertex> ring;
  std::vector<Cell> cells;         ///< cells[i] = (s, n, r_i, r_{i+1})
  std::vector<Face> ring_faces;    ///< ring_faces[i] = (s, n, r_i)
  bool closed = true;
};

/// New tets for the given ring triangles (edge_ring.hpp's new_tets for each).
template <typename Vertex>
std::vector<std::array<Vertex, 4>> ring_tets(const Vertex& s, const Vertex& n, const std::vector<Vertex>& ring,
                                              const std::vector<std::array<int, 3>>& triangles) {
  std::vector<std::array<Vertex, 4>> out;
  for (const auto& t : triangles) {
    for (const auto& tet : new_tets(s, n, ring[static_cast<std::size_t>(t[0])], ring[static_cast<std::size_t>(t[1])],
                                    ring[static_cast<std::size_t>(t[2])])) {
      out.push_back(tet);
    }
  }
  return out;
}

}  // namespace meshswap::swap
