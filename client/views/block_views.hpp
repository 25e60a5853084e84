#pragma once
// BlockView2D and BlockView3D: BlockSwapView under the names of the kernels' concepts
// (swap2d/edge_swap_view.hpp, swap3d/swap_view_3d.hpp). Every handle is a local id of the
// copy (LocalMesh); kNoLocal is "no cell".
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "views/block_swap_view.hpp"

namespace meshswap::views {

class BlockView2D {
 public:
  using Edge = Local;
  using Cell = Local;
  using Vertex = Local;

  BlockView2D(ApiMesh api, Scope scope = {}) : view_(api, scope) {}

  swap::LargeVector<Edge> edges_in_scope() { return view_.facets_in_scope(); }
  bool in_scope(Edge e) const { return view_.in_scope(e); }
  bool is_live(Edge e) const { return view_.is_live(e); }
  std::array<Cell, 2> edge_cells(Edge e) const { return mesh().facet_cells(e); }
  bool is_cell(Cell c) const { return c != kNoLocal; }
  std::array<Vertex, 3> cell_vertices(Cell c) const { return first3(mesh().cell(c).vertices); }
  std::array<Edge, 3> cell_edges(Cell c) const { return first3(mesh().cell(c).facets); }
  std::array<double, 3> coords(Vertex v) const { return mesh().coords(v); }
  /// The copy numbers vertices in the database's order of listing them: the input's.
  std::uint32_t input_order(Vertex v) const { return v; }
  int edge_model_dim(Edge e) const { return mesh().model_dim(mesh().facet_model(e)); }
  Local cell_region(Cell c) const { return mesh().cell(c).region; }
  std::vector<Cell> replace_cells(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 3>> new_cells) {
    return view_.replace_cells(old_cells, flat(new_cells), kNoLocal);
  }
  /// The 2D swap's pass ended: the database may apply what is queued while the next runs.
  void pass_ended() { view_.send_queued(); }
  void finish() { view_.finish(); }

 private:
  const LocalMesh& mesh() const { return view_.mesh(); }
  static std::array<Local, 3> first3(const std::array<Local, 4>& a) { return {a[0], a[1], a[2]}; }
  BlockSwapView view_;
};

class BlockView3D {
 public:
  using Face = Local;
  using Cell = Local;
  using Vertex = Local;
  using Model = Local;

  BlockView3D(ApiMesh api, Scope scope = {}) : view_(api, scope) {}

  swap::LargeVector<Face> faces_in_scope() { return view_.facets_in_scope(); }
  bool in_scope(Face f) const { return view_.in_scope(f); }
  bool is_live(Face f) const { return view_.is_live(f); }
  std::array<Cell, 2> face_cells(Face f) const { return mesh().facet_cells(f); }
  bool is_cell(Cell c) const { return c != kNoLocal; }
  std::array<Vertex, 4> cell_vertices(Cell c) const { return mesh().cell(c).vertices; }
  /// Dense numbers (swap_view_3d.hpp): local ids are dense already.
  std::size_t vertex_index(Vertex v) const { return v; }
  std::size_t cell_index(Cell c) const { return c; }
  std::size_t face_index(Face f) const { return f; }
  std::array<Face, 4> cell_faces(Cell c) const { return mesh().cell(c).facets; }
  /// ListsFaceVertices (swap_view_3d.hpp).
  std::array<Vertex, 3> face_vertices(Face f) const { return mesh().facet_vertices(f); }
  std::array<double, 3> coords(Vertex v) const { return mesh().coords(v); }
  /// The copy numbers vertices in the database's order of listing them: the input's.
  std::uint32_t input_order(Vertex v) const { return v; }
  Model face_model(Face f) const { return mesh().facet_model(f); }
  int model_dim(Model m) const { return mesh().model_dim(m); }
  Model cell_region(Cell c) const { return mesh().cell(c).region; }
  std::vector<Cell> replace_cells(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 4>> new_cells,
                                  Model new_boundary) {
    return view_.replace_cells(old_cells, flat(new_cells), new_boundary);
  }
  void finish() { view_.finish(); }

 private:
  const LocalMesh& mesh() const { return view_.mesh(); }
  BlockSwapView view_;
};

}  // namespace meshswap::views
