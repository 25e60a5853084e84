#pragma once
// NativeView3D: the 3D swap's view of a MeshDb, inline on the database's arrays (the
// "native" linkage). Scope and replacement: see native_scope.hpp.
#include <array>

#include "db/native_scope.hpp"

namespace meshswap::db {

class NativeView3D : public NativeScope {
 public:
  using Face = Handle;
  using Cell = Handle;
  using Vertex = std::uint32_t;  // the slot: a swap neither makes nor removes vertices
  using Model = ModelIndex;

  using NativeScope::NativeScope;

  swap::LargeVector<Face> faces_in_scope() { return facets_in_scope(); }
  bool is_live(Face f) const { return db_.facet_slots().live(f); }
  std::array<Cell, 2> face_cells(Face f) const {
    const auto& side = db_.facet_cells(f.index());
    return {cell_handle(side[0]), cell_handle(side[1])};
  }
  bool is_cell(Cell c) const { return !c.is_null(); }
  /// Positively oriented; face i of the cell is opposite vertex i.
  std::array<Vertex, 4> cell_vertices(Cell c) const { return db_.cell_vertices(c.index()); }
  std::array<Face, 4> cell_faces(Cell c) const {
    const auto& f = db_.cell_facets(c.index());
    return {face(f[0]), face(f[1]), face(f[2]), face(f[3])};
  }
  /// Dense numbers (swap_view_3d.hpp): the slots; a cell's slot is reused only once it is gone.
  std::size_t vertex_index(Vertex v) const { return v; }
  std::size_t cell_index(Cell c) const { return c.index(); }
  std::size_t face_index(Face f) const { return f.index(); }
  std::array<double, 3> coords(Vertex v) const {
    const double* p = db_.vertex_xyz(v);
    return {p[0], p[1], p[2]};
  }
  /// Vertices are never deleted: their slots are the input's order.
  std::uint32_t input_order(Vertex v) const { return v; }
  /// ListsFaceVertices (swap_view_3d.hpp).
  std::array<Vertex, 3> face_vertices(Face f) const { return db_.facet_vertices(f.index()); }
  /// The model entity the face is classified on, and its dimension (2: a model face).
  Model face_model(Face f) const { return db_.facet_class(f.index()); }
  int model_dim(Model m) const { return db_.model().dim_of(m); }
  Model cell_region(Cell c) const { return db_.cell_class(c.index()); }
  /// Prefetching (swap_view_3d.hpp's PrefetchesAhead): what is_live, face_cells and
  /// face_vertices read;
  /// then, reading only that, what the face's cells' handles, vertices and faces read; what
  /// coords reads.
  void prefetch_face(Face f) const {
    db_.facet_slots().prefetch(f.index());
    __builtin_prefetch(&db_.facet_cells(f.index()));
    __builtin_prefetch(&db_.facet_vertices(f.index()));
  }
  void prefetch_cells_of(Face f) const {
    for (std::uint32_t c : db_.facet_cells(f.index())) {
      if (c == MeshDb::kNone) continue;
      db_.cell_slots().prefetch(c);
      __builtin_prefetch(&db_.cell_vertices(c));
      __builtin_prefetch(&db_.cell_facets(c));
    }
  }
  void prefetch_vertex(Vertex v) const { __builtin_prefetch(db_.vertex_xyz(v)); }
  template <typename Fn>
  void for_each_cell_around(Vertex v, Fn fn) const {
    for (std::uint32_t c : db_.vertex_cells(v)) fn(db_.cell_slots().handle(c));
  }
  /// new_boundary: the model face for boundary faces the replacement creates (or any value
  /// when it creates none).
  std::vector<Cell> replace_cells(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 4>> new_cells,
                                  Model new_boundary) {
    db_.let_facet_index_lapse();  // the swap never looks a facet up by its vertices
    return replace_cavity(old_cells, new_cells, new_boundary);
  }

 private:
  Cell cell_handle(std::uint32_t slot) const { return slot == MeshDb::kNone ? Cell{} : db_.cell_slots().handle(slot); }
  Face face(std::uint32_t slot) const { return db_.facet_slots().handle(slot); }
};

}  // namespace meshswap::db
