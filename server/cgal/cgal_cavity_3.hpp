#pragma once
// Replacing a cavity of a C3T3 by new cells, in place, with CGAL's own data structure calls
// (create_cell, set_adjacency, delete_cell) and the complex's own bookkeeping
// (add_to_complex, remove_from_complex), so that CGAL's counts and validity hold after it.
//
// The cavity is the old cells of one region. Its boundary facets are matched to the new
// cells' facets by their vertices, and take their outer neighbour and surface patch over.
// A boundary reconfiguration (the new cells' boundary is not the old one's: a swap of
// coplanar boundary faces) also replaces what lies beyond the changed boundary facets, which
// in a triangulation closed around the infinite vertex ∞ are the infinite cells on them:
//
//        old boundary facets F1 F2 (one model face)    new boundary facets G1 G2
//        infinite cells (F1, ∞) (F2, ∞)  deleted        (G1, ∞) (G2, ∞)  created
//
// Beyond a changed boundary facet there must be an infinite cell (not a finite cell outside
// the complex, which only a different swap of that cell could follow): std::logic_error else.
#include <algorithm>
#include <array>
#include <span>
#include <stdexcept>
#include <vector>

#include "cgal_keys_3.hpp"

namespace meshswap::cgal {

template <typename C3t3>
class CavityReplacement3 {
  using Tr = typename C3t3::Triangulation;
  using Vertex = typename Tr::Vertex_handle;
  using Cell = typename Tr::Cell_handle;
  using Patch = typename C3t3::Surface_patch_index;
  using Key = CgalFace<Vertex, Cell>;

 public:
  explicit CavityReplacement3(C3t3& c3t3) : c3t3_(c3t3), tr_(c3t3.triangulation()) {}

  /// Deletes old_cells, creates new_cells (positive, on the old cells' subdomain), new
  /// boundary facets on surface patch new_boundary. Returns the new cells in order.
  std::vector<Cell> replace(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 4>> new_cells,
                            Patch new_boundary) {
    const auto region = old_cells.front()->subdomain_index();
    collect_new_facets(new_cells);
    collect_dead(old_cells);
    collect_outer();
    std::vector<std::array<Vertex, 4>> made = with_infinite_cells(new_cells);
    for (const auto& [c, i] : replaced_boundary_) c3t3_.remove_from_complex(c, i);
    for (Cell c : dead_) {
      c3t3_.remove_from_complex(c);
      tr_.tds().delete_cell(c);
    }
    std::vector<Cell> cells;
    for (std::size_t n = 0; n < made.size(); ++n) {
      cells.push_back(tr_.tds().create_cell(made[n][0], made[n][1], made[n][2], made[n][3]));
      if (n < new_cells.size()) c3t3_.add_to_complex(cells.back(), region);
      for (const Vertex& v : made[n]) v->set_cell(cells.back());
    }
    link(cells);
    for (std::size_t n = new_cells.size(); n < cells.size(); ++n) {
      const auto [c, i] = new_boundary_[n - new_cells.size()];
      c3t3_.add_to_complex(cells[c], i, new_boundary);
    }
    cells.resize(new_cells.size());
    return cells;
  }

 private:
  struct Outer {  // a facet of the cavity's boundary, seen from outside
    Key key;
    Cell cell;
    int index;
    Patch patch;
  };

  static bool is_among(const Key& k, const std::vector<Key>& keys) {
    return std::find(keys.begin(), keys.end(), k) != keys.end();
  }
  bool is_dead(Cell c) const { return std::find(dead_.begin(), dead_.end(), c) != dead_.end(); }

  void collect_new_facets(std::span<const std::array<Vertex, 4>> new_cells) {
    new_facets_.clear();
    for (const auto& q : new_cells)
      for (int i = 0; i < 4; ++i) new_facets_.push_back(key_of(q, i));
  }

  /// The old cells, and the infinite cells beyond old boundary facets the new cells lack.
  void collect_dead(std::span<const Cell> old_cells) {
    dead_.assign(old_cells.begin(), old_cells.end());
    replaced_boundary_.clear();
    for (Cell d : old_cells) {
      for (int i = 0; i < 4; ++i) {
        const Cell n = d->neighbor(i);
        if (c3t3_.is_in_complex(n) || is_among(facet_key<Vertex, Cell>(d, i), new_facets_)) continue;
        if (!tr_.is_infinite(n))
          throw std::logic_error("CGAL cavity: a changed boundary facet lies on a finite cell outside the complex");
        replaced_boundary_.push_back({d, i});
        dead_.push_back(n);
      }
    }
  }

  void collect_outer() {
    outer_.clear();
    for (Cell d : dead_) {
      for (int i = 0; i < 4; ++i) {
        const Cell n = d->neighbor(i);
        if (!is_dead(n)) outer_.push_back({facet_key<Vertex, Cell>(d, i), n, n->index(d), d->surface_patch_index(i)});
      }
    }
  }

  /// The new cells, then an infinite cell on each new facet that is neither an old boundary
  /// facet nor shared by two new cells (CGAL's orientation for (∞, facet), as its tet soup
  /// loader makes them).
  std::vector<std::array<Vertex, 4>> with_infinite_cells(std::span<const std::array<Vertex, 4>> new_cells) {
    std::vector<std::array<Vertex, 4>> made(new_cells.begin(), new_cells.end());
    new_boundary_.clear();
    for (std::size_t f = 0; f < new_facets_.size(); ++f) {
      const Key& k = new_facets_[f];
      if (std::count(new_facets_.begin(), new_facets_.end(), k) > 1 || outer_of(k)) continue;
      const auto& w = new_cells[f / 4];
      const int i = static_cast<int>(f % 4);
      const Vertex inf = tr_.infinite_vertex();
      made.push_back(i == 0 || i == 2 ? std::array<Vertex, 4>{inf, w[(i + 2) & 3], w[(i + 1) & 3], w[(i + 3) & 3]}
                                      : std::array<Vertex, 4>{inf, w[(i + 3) & 3], w[(i + 1) & 3], w[(i + 2) & 3]});
      new_boundary_.push_back({f / 4, i});
    }
    return made;
  }

  const Outer* outer_of(const Key& k) const {
    for (const Outer& o : outer_)
      if (o.key == k) return &o;
    return nullptr;
  }

  /// Each new cell's facet to its outer neighbour (taking its patch over) or to the other
  /// new cell on it.
  void link(const std::vector<Cell>& cells) {
    std::vector<std::pair<Key, int>> open;  // a new facet waiting for its second cell: key, cell*4+i
    for (std::size_t n = 0; n < cells.size(); ++n) {
      for (int i = 0; i < 4; ++i) {
        const Key k = facet_key<Vertex, Cell>(cells[n], i);
        if (const Outer* o = outer_of(k)) {
          tr_.tds().set_adjacency(cells[n], i, o->cell, o->index);
          cells[n]->set_surface_patch_index(i, o->patch);
          continue;
        }
        const auto twin = std::find_if(open.begin(), open.end(), [&](const auto& e) { return e.first == k; });
        if (twin == open.end()) {
          open.emplace_back(k, static_cast<int>(4 * n) + i);
          continue;
        }
        tr_.tds().set_adjacency(cells[n], i, cells[static_cast<std::size_t>(twin->second / 4)], twin->second % 4);
        open.erase(twin);
      }
    }
    if (!open.empty()) throw std::logic_error("CGAL cavity: a new facet has no cell on its other side");
  }

  static Key key_of(const std::array<Vertex, 4>& q, int i) {
    return {rising(q[(i + 1) & 3], q[(i + 2) & 3], q[(i + 3) & 3]), Cell()};
  }

  C3t3& c3t3_;
  Tr& tr_;
  std::vector<Key> new_facets_;                       // 4 per new cell, in order
  std::vector<Cell> dead_;                            // old cells, then infinite cells beyond
  std::vector<std::pair<Cell, int>> replaced_boundary_;
  std::vector<Outer> outer_;
  std::vector<std::pair<std::size_t, int>> new_boundary_;  // (new cell, facet) under each new infinite cell
};

}  // namespace meshswap::cgal
