#pragma once
// EdgeSwapper2D: 2D edge swapping over any EdgeSwapView2D (the paper's Swap2D).
//
// An edge may be swapped when it lies inside one model region (two cells of the same region,
// the edge not on a model edge) and its quadrilateral is strictly convex; it is swapped when
// the criterion strictly improves (decide.hpp). With recursion (the paper's Figure 4) a swap
// queues the four outer edges of its quadrilateral, most recent first; without it, plain
// passes repeat until one swaps nothing. Either way swap_all ends with every in-scope edge
// locally optimal, so a second call returns 0.
//
// The first pass visits the edges in the order of their vertex pairs (by the vertices' places
// in the input: support/vertex_tuple_order.hpp); each later pass visits the edges of the pass
// before that are still live, in that order, then the diagonals that pass made that are
// still live, in the order made. So the swap asks the view for its edges once (a view that
// queues its changes need not wait for them to land before the next pass), and the order,
// like everything else the swap does, depends on the mesh alone: the same on every view. A swap deletes
// one edge and makes one, so each pass visits every live in-scope edge exactly once. A view
// with pass_ended() hears of each pass's end (one that queues its changes sends them then,
// to be applied while the next pass runs).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "support/flat_map.hpp"
#include "support/huge_pages.hpp"
#include "support/index_in.hpp"
#include "support/vertex_tuple_order.hpp"
#include "swap2d/decide.hpp"
#include "swap2d/edge_swap_view.hpp"

namespace meshswap::swap {

struct SwapResult {
  std::size_t swaps = 0;
  std::size_t passes = 0;
};

template <EdgeSwapView2D View>
class EdgeSwapper2D {
 public:
  using Edge = typename View::Edge;
  using Cell = typename View::Cell;

  EdgeSwapper2D(View& view, CriterionChoice choice, bool recursion)
      : view_(view), choice_(choice), recursion_(recursion) {}

  /// Swaps edge e if it should be, and with recursion whatever that makes swappable around
  /// it; returns the number of swaps.
  std::size_t swap(Edge e) { return swap_listed(e, ticks_); }

  /// Called with the totals so far every kProgressEdges edges visited and after each pass.
  using Progress = std::function<void(const SwapResult&)>;
  static constexpr std::size_t kProgressEdges = 1 << 16;

  /// Swaps until no in-scope edge should be swapped; returns the swaps and passes made.
  SwapResult swap_all(const Progress& progress = {}) {
    SwapResult result;
    LargeVector<Edge> edges = edges_in_order();
    for (;;) {
      const std::size_t swaps_before = result.swaps;
      std::size_t visited = 0;
      made_.clear();
      pass_start_ = ticks_;
      for (Edge e : edges) {
        result.swaps += swap_listed(e, pass_start_);
        if (progress && ++visited % kProgressEdges == 0) progress(result);
      }
      ++result.passes;
      if constexpr (requires { view_.pass_ended(); }) view_.pass_ended();
      if (progress) progress(result);
      if (result.swaps == swaps_before) return result;
      edges = next_pass(edges);
    }
  }

 private:
  using Vertex = typename View::Vertex;

  LargeVector<Edge> edges_in_order() const {
    return sorted_by_vertex_tuple<2>(view_.edges_in_scope(), [&](Edge e) {
      const auto cells = view_.edge_cells(e);
      const Cell c = view_.is_cell(cells[0]) ? cells[0] : cells[1];
      const auto v = view_.cell_vertices(c);
      const auto i = static_cast<std::size_t>(index_in(view_.cell_edges(c), e));
      return rising<2>({view_.input_order(v[(i + 1) % 3]), view_.input_order(v[(i + 2) % 3])});
    });
  }

  // Swaps e, listed (or made) when ticks_ was `listed`, if it should be, and with recursion
  // what that makes swappable around it.
  std::size_t swap_listed(Edge e, std::uint64_t listed) {
    pending_.clear();
    std::size_t swaps = gone_since(e, listed) ? 0 : try_swap(e);
    if (swaps && recursion_) swaps += drain_pending();
    pending_.clear();
    return swaps;
  }

  // Whether edge e, listed at tick `listed`, was deleted since (NamesEdgesByVertices; a
  // view of handles tells by is_live). Delaunay's flips never make a deleted edge again
  // (each lowers the lifted triangulation), so it keeps no note.
  bool tracks_gone() const { return NamesEdgesByVertices<View> && choice_.criterion != Criterion::delaunay; }
  bool gone_since(const Edge& e, std::uint64_t listed) const {
    if constexpr (NamesEdgesByVertices<View>) {
      if (!tracks_gone()) return false;
      const std::uint64_t* gone = gone_at_.find(e);
      return gone && *gone > listed;
    } else {
      return false;
    }
  }

  bool try_swap(Edge e) {
    if (!view_.is_live(e) || !view_.in_scope(e)) return false;
    const auto cells = view_.edge_cells(e);
    if (!view_.is_cell(cells[0]) || !view_.is_cell(cells[1])) return false;  // boundary
    if (view_.edge_model_dim(e) != 2) return false;                          // on a model edge
    if (view_.cell_region(cells[0]) != view_.cell_region(cells[1])) return false;
    const Local local = local_configuration(e, cells);
    if (!is_strictly_convex(local.quad) || !swap_improves(choice_, local.quad)) return false;
    const std::array<std::array<Vertex, 3>, 2> next{{{local.a, local.d, local.c}, {local.d, local.b, local.c}}};
    ++ticks_;
    if constexpr (NamesEdgesByVertices<View>) {
      if (tracks_gone()) gone_at_[e] = ticks_;
    }
    const std::vector<Cell> made = view_.replace_cells(std::span<const Cell>(local.cells),
                                                       std::span<const std::array<Vertex, 3>>(next));
    made_.push_back({view_.cell_edges(made[0])[0], ticks_});  // opposite a: the new diagonal (c d)
    for (Edge outer : local.outer) pending_.push_back({outer, ticks_});
    return true;
  }

  // The edges of the pass just made that are still live, in its order, then the diagonals
  // it made that are still live, in the order made (see the file comment).
  LargeVector<Edge> next_pass(const LargeVector<Edge>& visited) const {
    LargeVector<Edge> next;
    next.reserve(visited.size());
    for (Edge e : visited) {
      if (view_.is_live(e) && !gone_since(e, pass_start_)) next.push_back(e);
    }
    for (const auto& [e, made_at] : made_) {
      if (view_.is_live(e) && !gone_since(e, made_at)) next.push_back(e);
    }
    return next;
  }

  // The quadrilateral of edge (a, b) as edge_quad.hpp draws it, with its cells and the
  // four outer edges (b c), (c a), (a d), (d b); a before b in input order, whatever the
  // view's order of the edge's cells.
  struct Local {
    Vertex a, b, c, d;
    std::array<Cell, 2> cells;
    std::array<Edge, 4> outer;
    EdgeQuad quad;
  };

  // One side of an edge: its cell's vertices (counter-clockwise) and edges, and i, the place
  // of the vertex opposite the edge (the edge's own place among the cell's edges).
  struct Side {
    std::array<Vertex, 3> v;
    std::array<Edge, 3> edges;
    std::size_t i;
  };
  Side side_of(Cell c, Edge e) const {
    Side s{view_.cell_vertices(c), view_.cell_edges(c), 0};
    s.i = static_cast<std::size_t>(index_in(s.edges, e));
    return s;
  }

  Local local_configuration(Edge e, std::array<Cell, 2> cells) const {
    Side left = side_of(cells[0], e), right = side_of(cells[1], e);
    // On the left, a and b follow c (left.v[i]); a comes before b in input order.
    if (view_.input_order(left.v[(left.i + 1) % 3]) > view_.input_order(left.v[(left.i + 2) % 3])) {
      std::swap(left, right);
      std::swap(cells[0], cells[1]);
    }
    const std::size_t i = left.i, j = right.i;
    Local l{left.v[(i + 1) % 3], left.v[(i + 2) % 3], left.v[i], right.v[j], cells, {}, {}};
    l.outer = {left.edges[(i + 1) % 3], left.edges[(i + 2) % 3], right.edges[(j + 1) % 3], right.edges[(j + 2) % 3]};
    l.quad = {view_.coords(l.a), view_.coords(l.b), view_.coords(l.c), view_.coords(l.d)};
    return l;
  }

  std::size_t drain_pending() {
    std::size_t swaps = 0;
    while (!pending_.empty()) {
      const auto [e, pushed] = pending_.back();
      pending_.pop_back();
      if (!gone_since(e, pushed)) swaps += try_swap(e);
    }
    return swaps;
  }

  View& view_;
  CriterionChoice choice_;
  bool recursion_;
  // Ticks: ticks_ counts the swaps made; an edge listed or queued remembers the tick then.
  std::uint64_t ticks_ = 0;
  std::uint64_t pass_start_ = 0;
  std::vector<std::pair<Edge, std::uint64_t>> pending_;  // queued by recursion, with the tick
  std::vector<std::pair<Edge, std::uint64_t>> made_;     // the diagonals this pass made, in order, with the tick
  // NamesEdgesByVertices: the tick each edge was last deleted at.
  std::conditional_t<NamesEdgesByVertices<View>, FlatMap<Edge, std::uint64_t>, std::monostate> gone_at_;
};

}  // namespace meshswap::swap
