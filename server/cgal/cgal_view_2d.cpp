#include "cgal_view_2d.hpp"

#include <algorithm>

namespace meshswap::cgal {

// The old faces go, the new ones take their outer edges over by vertex pair, with the
// constraint flag and model edge each outer edge had (on its outside too, untouched), and
// share the new diagonal, free. Whole or not at all: nothing changes until every outer edge
// is known.
std::vector<CgalView2D::Cell> CgalView2D::replace_cells(std::span<const Cell> old_cells,
                                                        std::span<const std::array<Vertex, 3>> new_cells) {
  struct Outer {
    Edge key;
    Cell cell;
    int index;
    bool constrained;
    int model;
  };
  const auto is_old = [&](Cell f) { return std::find(old_cells.begin(), old_cells.end(), f) != old_cells.end(); };
  std::vector<Outer> outer;
  for (Cell f : old_cells) {
    for (int i = 0; i < 3; ++i) {
      const Cell n = f->neighbor(i);
      if (is_old(n)) continue;
      outer.push_back({edge_of(f, i), n, n->index(f), f->is_constrained(i), f->info().edge_model[static_cast<std::size_t>(i)]});
    }
  }
  const int region = old_cells.front()->info().region;
  for (Cell f : old_cells) ct_.tds().delete_face(f);
  std::vector<Cell> made;
  for (const auto& q : new_cells) {
    made.push_back(ct_.tds().create_face(q[0], q[1], q[2]));
    made.back()->info().region = region;
    for (const Vertex& v : q) v->set_face(made.back());
  }
  std::vector<std::pair<Edge, int>> open;  // a new edge waiting for its second face: key, face*3+i
  for (std::size_t n = 0; n < made.size(); ++n) {
    for (int i = 0; i < 3; ++i) {
      const Edge key = edge_of(made[n], i);
      const auto o = std::find_if(outer.begin(), outer.end(), [&](const Outer& x) { return x.key == key; });
      if (o != outer.end()) {
        ct_.tds().set_adjacency(made[n], i, o->cell, o->index);
        made[n]->set_constraint(i, o->constrained);
        made[n]->info().edge_model[static_cast<std::size_t>(i)] = o->model;
        continue;
      }
      const auto twin = std::find_if(open.begin(), open.end(), [&](const auto& e) { return e.first == key; });
      if (twin == open.end()) {
        open.emplace_back(key, static_cast<int>(3 * n) + i);
        continue;
      }
      ct_.tds().set_adjacency(made[n], i, made[static_cast<std::size_t>(twin->second / 3)], twin->second % 3);
      open.erase(twin);
    }
  }
  if (!open.empty()) throw std::logic_error("CGAL 2D replacement: a new edge has no face on its other side");
  return made;
}

}  // namespace meshswap::cgal
