#pragma once
// The tets around an edge (s, n), as the edge swap needs them.
//
//            n                 Ring r_0 .. r_{N-1}: the tets are (s, n, r_i, r_{i+1}), each
//          / | \               positive, so the ring turns counter-clockwise seen from n.
//   r_0 --/--+--\-- r_2        Closed for an interior edge (N tets, r_N = r_0); open for an
//         \  |  /              edge on the boundary (N-1 tets, r_0 and r_{N-1} on it).
//            s
// The new tets of a ring triangle (r_i, r_j, r_k), i < j < k, are (r_i, r_j, r_k, n) and
// (r_i, r_k, r_j, s): all positive exactly when the new configuration is valid.
#include <array>
#include <optional>
#include <vector>

namespace meshswap::swap {

template <typename Vertex, typename Cell, typename Face>
struct EdgeStar {
  Vertex s, n;
  std::vector<Vertex> ring;
  std::vector<Cell> cells;         ///< cells[i] = (s, n, r_i, r_{i+1})
  std::vector<Face> ring_faces;    ///< ring_faces[i] = (s, n, r_i)
  bool closed = true;
};

/// New tets for the given ring triangles.
template <typename Vertex>
std::vector<std::array<Vertex, 4>> ring_tets(const Vertex& s, const Vertex& n, const std::vector<Vertex>& ring,
                                              const std::vector<std::array<int, 3>>& triangles) {
  std::vector<std::array<Vertex, 4>> out;
  for (const auto& t : triangles) {
    const Vertex& a = ring[static_cast<std::size_t>(t[0])];
    const Vertex& b = ring[static_cast<std::size_t>(t[1])];
    const Vertex& c = ring[static_cast<std::size_t>(t[2])];
    out.push_back({a, b, c, n});
    out.push_back({a, c, b, s});
  }
  return out;
}

}  // namespace meshswap::swap
