#pragma once
// Walking the faces sandwiched between two vertices through a SwapView3D: the tree of
// candidate faces a multi-face removal chooses from (face_removal.hpp), grown from one
// interior face across its edges, breadth first.
//
//   face t = (p, q, r), tets (p, q, r, u) above and (t, w) below. Across its edge (p, q):
//   the tet above beyond the face (p, q, u) is (p, q, u, x), the tet below beyond (p, q, w) is
//   (p, q, w, y). When x = y, the face (q, p, x) is sandwiched too: it joins the tree, and
//   removing it with t removes the faces (p, q, u) and (p, q, w) between them.
//
// Only what a swap may remove joins: faces inside one region and off every model face (the
// faces between the tree's faces too), so that the cavity's outer faces, which the swap keeps,
// hold all the classification. The tree, its vertex numbering and the choice of u (the
// sandwich's apex of lower input order) depend on the mesh alone: each face's vertices start
// at the one of lowest input order, and its edges are crossed in that order.
#include <array>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "support/index_in.hpp"
#include "support/permutation_parity.hpp"
#include "swap3d/edge_walk.hpp"
#include "swap3d/face_removal.hpp"
#include "swap3d/swap_view_3d.hpp"

namespace meshswap::swap {

template <typename Vertex, typename Cell>
struct Sandwich {
  Vertex u, w;
  std::vector<Vertex> vertices;            ///< the tree's vertices, by the index its faces use
  std::vector<SandwichTriangle> tree;      ///< breadth first, the starting face at 0
  std::vector<std::array<Cell, 2>> cells;  ///< per tree face: its tet above (apex u), below (apex w)
};

namespace sandwich_detail {

template <SwapView3D V>
class SandwichWalk {
 public:
  using Vertex = typename V::Vertex;
  using Cell = typename V::Cell;
  using Face = typename V::Face;

  SandwichWalk(const V& view, std::size_t max_faces) : view_(view), max_faces_(max_faces) {}

  std::optional<Sandwich<Vertex, Cell>> from(Face f) {
    const auto sides = view_.face_cells(f);
    if (!view_.is_cell(sides[0]) || !view_.is_cell(sides[1]) || !removable(f)) return std::nullopt;
    if (!(view_.cell_region(sides[0]) == view_.cell_region(sides[1]))) return std::nullopt;
    const Vertex a = walk_detail::vertex_opposite(view_, sides[0], f);
    const Vertex b = walk_detail::vertex_opposite(view_, sides[1], f);
    const bool a_is_u = view_.input_order(a) < view_.input_order(b);
    const Cell above = a_is_u ? sides[0] : sides[1], below = a_is_u ? sides[1] : sides[0];
    out_.u = a_is_u ? a : b;
    out_.w = a_is_u ? b : a;
    const auto t = base_of(above, out_.u);
    add(t, {SandwichTriangle::kNone, SandwichTriangle::kNone, SandwichTriangle::kNone}, above, below);
    for (std::size_t i = 0; i < out_.tree.size(); ++i) grow(i);
    return std::move(out_);
  }

 private:
  // The face of `above` opposite u, ordered so that (t_0, t_1, t_2, u) is positive.
  std::array<Vertex, 3> base_of(Cell above, Vertex u) const {
    const auto cv = view_.cell_vertices(above);
    const int iu = index_in(cv, u);
    std::array<int, 4> order{0, 0, 0, iu};
    for (int j = 0, k = 0; j < 4; ++j) {
      if (j != iu) order[static_cast<std::size_t>(k++)] = j;
    }
    if (!is_even_permutation(order)) std::swap(order[0], order[1]);
    return {cv[static_cast<std::size_t>(order[0])], cv[static_cast<std::size_t>(order[1])],
            cv[static_cast<std::size_t>(order[2])]};
  }

  bool removable(Face f) const { return view_.model_dim(view_.face_model(f)) == 3; }

  // Crosses each edge of tree face i but the parent's: a sandwiched face across joins.
  void grow(std::size_t i) {
    for (int k = 0; k < 3; ++k) {
      if (out_.tree[i].next[static_cast<std::size_t>(k)] != SandwichTriangle::kNone) continue;  // the parent's
      if (out_.tree.size() >= max_faces_) return;
      const auto& t = out_.tree[i].v;
      const Vertex p = out_.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
      const Vertex q = out_.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>((k + 1) % 3)])];
      const Vertex r = out_.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>((k + 2) % 3)])];
      const auto found = across_edge(out_.cells[i], p, q, r);
      if (!found) continue;
      const int child = static_cast<int>(out_.tree.size());
      add({q, p, found->x}, {SandwichTriangle::kParent, SandwichTriangle::kNone, SandwichTriangle::kNone},
          found->above, found->below);
      out_.tree[i].next[static_cast<std::size_t>(k)] = child;
    }
  }

  struct Across {
    Vertex x;
    Cell above, below;
  };
  // The sandwiched face (q, p, x) across the edge (p, q) of a tree face (p, q, r), if any.
  std::optional<Across> across_edge(const std::array<Cell, 2>& cells, Vertex p, Vertex q, Vertex r) const {
    using namespace walk_detail;
    const Face up = face_opposite(view_, cells[0], r), down = face_opposite(view_, cells[1], r);
    if (!removable(up) || !removable(down)) return std::nullopt;
    const Cell above = across(view_, up, cells[0]), below = across(view_, down, cells[1]);
    if (!view_.is_cell(above) || !view_.is_cell(below)) return std::nullopt;
    const auto region = view_.cell_region(cells[0]);
    if (!(view_.cell_region(above) == region) || !(view_.cell_region(below) == region)) return std::nullopt;
    const Vertex x = fourth_vertex(view_, above, p, q, out_.u);
    if (x == out_.w || !(fourth_vertex(view_, below, p, q, out_.w) == x)) return std::nullopt;
    if (!removable(face_opposite(view_, above, out_.u))) return std::nullopt;
    for (const auto& c : out_.cells) {
      if (c[0] == above) return std::nullopt;  // already in the tree: removing both would leave x inside
    }
    return Across{x, above, below};
  }

  // Adds a face (positive with u) and its edges' links, both turned to start at the
  // vertex of lowest input order.
  void add(const std::array<Vertex, 3>& t, const std::array<int, 3>& next, Cell above, Cell below) {
    std::size_t first = 0;
    for (std::size_t k = 1; k < 3; ++k) {
      if (view_.input_order(t[k]) < view_.input_order(t[first])) first = k;
    }
    SandwichTriangle made{};
    for (std::size_t k = 0; k < 3; ++k) {
      made.v[k] = index_of(t[(k + first) % 3]);
      made.next[k] = next[(k + first) % 3];
    }
    out_.tree.push_back(made);
    out_.cells.push_back({above, below});
  }

  int index_of(Vertex x) {
    const int known = index_in(out_.vertices, x);
    if (known >= 0) return known;
    out_.vertices.push_back(x);
    return static_cast<int>(out_.vertices.size() - 1);
  }

  const V& view_;
  std::size_t max_faces_;
  Sandwich<Vertex, Cell> out_;
};

}  // namespace sandwich_detail

/// The faces sandwiched with face f (interior, in one region, off the model faces): at most
/// max_faces of them, f first; std::nullopt when f itself is not removable.
template <SwapView3D V>
std::optional<Sandwich<typename V::Vertex, typename V::Cell>> sandwich_of(const V& view, typename V::Face f,
                                                                          std::size_t max_faces) {
  return sandwich_detail::SandwichWalk<V>(view, max_faces).from(f);
}

}  // namespace meshswap::swap
