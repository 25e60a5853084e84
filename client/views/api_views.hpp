#pragma once
// ApiView2D and ApiView3D: ApiSwapView (the paper's call pattern) under the names of the
// kernels' concepts (swap2d/edge_swap_view.hpp, swap3d/swap_view_3d.hpp). Every handle is an
// IDL Id. The block pattern's views are in block_views.hpp.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "views/api_swap_view.hpp"

namespace meshswap::views {

class ApiView2D {
 public:
  using Edge = Id;
  using Cell = Id;
  using Vertex = Id;

  explicit ApiView2D(ApiMesh api, Scope scope = {}) : view_(api, scope) {}

  swap::LargeVector<Edge> edges_in_scope() { return view_.facets_in_scope(); }
  bool in_scope(Edge e) const { return view_.in_scope(e); }
  bool is_live(Edge e) const { return view_.is_live(e); }
  std::array<Cell, 2> edge_cells(Edge e) const { return view_.facet_cells(e); }
  bool is_cell(Cell c) const { return c != 0; }
  std::array<Vertex, 3> cell_vertices(Cell c) const { return first3(view_.cell_vertices(c)); }
  std::array<Edge, 3> cell_edges(Cell c) const { return first3(view_.cell_facets(c)); }
  std::array<double, 3> coords(Vertex v) const { return view_.coords(v); }
  std::uint32_t input_order(Vertex v) const { return view_.input_order(v); }
  int edge_model_dim(Edge e) const { return view_.model_dim(view_.facet_model(e)); }
  Id cell_region(Cell c) const { return view_.cell_region(c); }
  std::vector<Cell> replace_cells(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 3>> new_cells) {
    return view_.replace_cells(old_cells, flat(new_cells), 0);
  }

 private:
  static std::array<Id, 3> first3(const std::array<Id, 4>& a) { return {a[0], a[1], a[2]}; }
  ApiSwapView view_;
};

class ApiView3D {
 public:
  using Face = Id;
  using Cell = Id;
  using Vertex = Id;
  using Model = Id;

  explicit ApiView3D(ApiMesh api, Scope scope = {}) : view_(api, scope) {}

  swap::LargeVector<Face> faces_in_scope() { return view_.facets_in_scope(); }
  bool in_scope(Face f) const { return view_.in_scope(f); }
  bool is_live(Face f) const { return view_.is_live(f); }
  std::array<Cell, 2> face_cells(Face f) const { return view_.facet_cells(f); }
  bool is_cell(Cell c) const { return c != 0; }
  std::array<Vertex, 4> cell_vertices(Cell c) const { return view_.cell_vertices(c); }
  std::array<Face, 4> cell_faces(Cell c) const { return view_.cell_facets(c); }
  std::array<double, 3> coords(Vertex v) const { return view_.coords(v); }
  std::uint32_t input_order(Vertex v) const { return view_.input_order(v); }
  Model face_model(Face f) const { return view_.facet_model(f); }
  int model_dim(Model m) const { return view_.model_dim(m); }
  Model cell_region(Cell c) const { return view_.cell_region(c); }
  std::vector<Cell> replace_cells(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 4>> new_cells,
                                  Model new_boundary) {
    return view_.replace_cells(old_cells, flat(new_cells), new_boundary);
  }

 private:
  ApiSwapView view_;
};

}  // namespace meshswap::views
