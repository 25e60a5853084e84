#pragma once
// NativeView2D: the 2D swap's view of a MeshDb, inline on the database's arrays (the
// "native" linkage). Handles carry generations, so an edge deleted by one swap and a new edge
// in its slot are never confused — the same answers a view over the interface gives.
//
// Scope and replacement: see native_scope.hpp.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "db/native_scope.hpp"

namespace meshswap::db {

class NativeView2D : public NativeScope {
 public:
  using Edge = Handle;
  using Cell = Handle;
  using Vertex = Handle;

  using NativeScope::NativeScope;

  swap::LargeVector<Edge> edges_in_scope() { return facets_in_scope(); }
  bool is_live(Edge e) const { return db_.facet_slots().live(e); }
  std::array<Cell, 2> edge_cells(Edge e) const {
    const auto& side = db_.facet_cells(e.index());
    return {cell_handle(side[0]), cell_handle(side[1])};
  }
  bool is_cell(Cell c) const { return !c.is_null(); }
  std::array<Vertex, 3> cell_vertices(Cell c) const {
    const auto& v = db_.cell_vertices(c.index());
    return {vertex_handle(v[0]), vertex_handle(v[1]), vertex_handle(v[2])};
  }
  std::array<Edge, 3> cell_edges(Cell c) const {
    const auto& f = db_.cell_facets(c.index());
    return {facet_handle(f[0]), facet_handle(f[1]), facet_handle(f[2])};
  }
  std::array<double, 3> coords(Vertex v) const {
    const double* p = db_.vertex_xyz(v.index());
    return {p[0], p[1], p[2]};
  }
  /// Vertices are never deleted: their slots are the input's order.
  std::uint32_t input_order(Vertex v) const { return v.index(); }
  int edge_model_dim(Edge e) const { return db_.model().dim_of(db_.facet_class(e.index())); }
  long long cell_region(Cell c) const { return db_.cell_class(c.index()); }
  std::vector<Cell> replace_cells(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 3>> new_cells);

 private:
  Cell cell_handle(std::uint32_t slot) const { return slot == MeshDb::kNone ? Cell{} : db_.cell_slots().handle(slot); }
  Vertex vertex_handle(std::uint32_t slot) const { return db_.vertex_slots().handle(slot); }
  Edge facet_handle(std::uint32_t slot) const { return db_.facet_slots().handle(slot); }
};

}  // namespace meshswap::db
