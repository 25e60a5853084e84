#pragma once
// Walking around an edge through a SwapView3D: the EdgeStar (edge_star.hpp) of (s, n), from
// any tet that has the edge, by crossing the faces (s, n, r_i) from tet to tet.
#include <optional>
#include <utility>

#include "support/index_in.hpp"
#include "support/permutation_parity.hpp"
#include "swap3d/edge_star.hpp"
#include "swap3d/swap_view_3d.hpp"

namespace meshswap::swap {
namespace walk_detail {

/// The face of cell c opposite its vertex x.
template <SwapView3D V>
typename V::Face face_opposite(const V& view, typename V::Cell c, typename V::Vertex x) {
  return view.cell_faces(c)[static_cast<std::size_t>(index_in(view.cell_vertices(c), x))];
}

/// The vertex of cell c opposite its face f.
template <SwapView3D V>
typename V::Vertex vertex_opposite(const V& view, typename V::Cell c, typename V::Face f) {
  return view.cell_vertices(c)[static_cast<std::size_t>(index_in(view.cell_faces(c), f))];
}

template <SwapView3D V>
typename V::Cell across(const V& view, typename V::Face f, typename V::Cell c) {
  const auto cells = view.face_cells(f);
  return cells[0] == c ? cells[1] : cells[0];
}

/// The vertex of c that is none of s, n, known.
template <SwapView3D V>
typename V::Vertex fourth_vertex(const V& view, typename V::Cell c, typename V::Vertex s, typename V::Vertex n,
                                 typename V::Vertex known) {
  for (auto x : view.cell_vertices(c)) {
    if (!(x == s) && !(x == n) && !(x == known)) return x;
  }
  return known;  // not reached: a tet has four distinct vertices
}

// An open star: extend it before r_0, across the face (s, n, r_0) of its first cell; false
// when the ring would grow past max_ring.
template <SwapView3D V, typename Star>
bool walk_backward(const V& view, Star& star, std::size_t max_ring) {
  for (;;) {
    const auto cur = star.cells.front();
    const auto prev = across(view, face_opposite(view, cur, star.ring[1]), cur);
    if (!view.is_cell(prev)) return true;
    if (star.ring.size() >= max_ring) return false;
    star.ring.push_front(fourth_vertex(view, prev, star.s, star.n, star.ring.front()));
    star.cells.push_front(prev);
  }
}

// Face (s, n, r_i): in cells[i] opposite r_{i+1}; for the last of an open star, in
// cells[i-1] opposite r_{i-1}.
template <SwapView3D V, typename Star>
void fill_ring_faces(const V& view, Star& star) {
  const std::size_t m = star.ring.size();
  for (std::size_t i = 0; i < m; ++i) {
    const bool from_next = i < star.cells.size();
    const auto c = from_next ? star.cells[i] : star.cells[i - 1];
    star.ring_faces.push_back(face_opposite(view, c, from_next ? star.ring[(i + 1) % m] : star.ring[i - 1]));
  }
}

}  // namespace walk_detail

/// The tets around edge (s, n), starting from `start`, which has it; nullopt when the ring
/// grows past max_ring vertices (at most kMaxStarRing).
template <SwapView3D V>
std::optional<EdgeStar<typename V::Vertex, typename V::Cell, typename V::Face>> edge_star(
    const V& view, typename V::Vertex s, typename V::Vertex n, typename V::Cell start,
    std::size_t max_ring = kMaxStarRing) {
  using namespace walk_detail;
  EdgeStar<typename V::Vertex, typename V::Cell, typename V::Face> star{s, n, {}, {}, {}, true};
  // (s, n, r_0, r_1) must be positive. start is positive in its own vertex order, so
  // (s, n, o_0, o_1), its other two vertices in that order, is positive exactly when it is
  // an even permutation of it.
  const auto cv = view.cell_vertices(start);
  std::array<int, 4> order{index_in(cv, s), index_in(cv, n), 0, 0};
  std::size_t k = 2;
  for (int i = 0; i < 4; ++i) {
    if (i != order[0] && i != order[1]) order[k++] = i;
  }
  if (!is_even_permutation(order)) std::swap(order[2], order[3]);
  star.ring.push_back(cv[static_cast<std::size_t>(order[2])]);
  star.ring.push_back(cv[static_cast<std::size_t>(order[3])]);
  star.cells.push_back(start);
  for (;;) {  // forward: across the face (s, n, r_last) of the last cell
    const auto cur = star.cells.back();
    const auto next = across(view, face_opposite(view, cur, star.ring[star.ring.size() - 2]), cur);
    if (!view.is_cell(next)) {
      star.closed = false;
      break;
    }
    const auto z = fourth_vertex(view, next, s, n, star.ring.back());
    star.cells.push_back(next);
    if (z == star.ring.front()) break;  // closed: next is (s, n, r_{N-1}, r_0)
    if (star.ring.size() >= max_ring) return std::nullopt;
    star.ring.push_back(z);
  }
  if (!star.closed && !walk_backward(view, star, max_ring)) return std::nullopt;
  fill_ring_faces(view, star);
  return star;
}

}  // namespace meshswap::swap
