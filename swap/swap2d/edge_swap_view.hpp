#pragma once
// EdgeSwapView2D: all that the 2D edge swap asks of a mesh. One implementation per linkage
// (the database's native view; views over the generated interfaces); every one gives the same
// answers about the mesh, so the swap does the same work on each: which swaps happen, and in
// which order, depends on the mesh alone (its vertices' input order, coordinates, cells,
// classification), never on handle values or a database's order of listing.
//
// Handles are values: Edge, Cell, Vertex. A view is bound to a scope (a set of the mesh and
// optionally a tag) fixed when it is made: in_scope(e) says whether the swap may touch edge e;
// entities a replacement creates join the scope.
#include <array>
#include <concepts>
#include <cstdint>
#include <span>
#include <vector>

#include "support/huge_pages.hpp"

namespace meshswap::swap {

template <typename V>
concept EdgeSwapView2D = requires(V& v, const V& cv, typename V::Edge e, typename V::Cell c,
                                  typename V::Vertex x, std::span<const typename V::Cell> old_cells,
                                  std::span<const std::array<typename V::Vertex, 3>> new_cells) {
  /// The in-scope edges, in any order (the swap sorts them): a large array.
  { v.edges_in_scope() } -> std::same_as<LargeVector<typename V::Edge>>;
  { cv.in_scope(e) } -> std::same_as<bool>;
  /// False once the edge is deleted (a stale handle is never a different, live edge).
  { cv.is_live(e) } -> std::same_as<bool>;
  /// The cells on the edge's two sides; count() of them is 1 on the boundary.
  { cv.edge_cells(e) } -> std::same_as<std::array<typename V::Cell, 2>>;
  { cv.is_cell(c) } -> std::same_as<bool>;  // false for the "no cell" value of edge_cells
  /// Counter-clockwise; edge i of the cell is opposite vertex i.
  { cv.cell_vertices(c) } -> std::same_as<std::array<typename V::Vertex, 3>>;
  { cv.cell_edges(c) } -> std::same_as<std::array<typename V::Edge, 3>>;
  { cv.coords(x) } -> std::same_as<std::array<double, 3>>;
  /// The vertex's place in the mesh's input (0, 1, 2 ...): the swap orders its work by these
  /// places alone (edge_swapper.hpp), never by handles or the order edges_in_scope lists.
  { cv.input_order(x) } -> std::convertible_to<std::uint32_t>;
  /// The dimension of the model entity the edge is classified on (1: a model edge, which
  /// is never swapped; 2: inside a region).
  { cv.edge_model_dim(e) } -> std::same_as<int>;
  /// An id of the cell's model region, equal for cells of one region.
  { cv.cell_region(c) } -> std::convertible_to<long long>;
  /// Deletes old_cells and every edge left without a cell, creates new_cells (counter-
  /// clockwise) on the old cells' region, their new edges classified on it too; new entities
  /// join the scope. Returns the new cells in order, each with its vertices in the order
  /// given. Applied whole or not at all.
  { v.replace_cells(old_cells, new_cells) } -> std::same_as<std::vector<typename V::Cell>>;
  // Optional: pass_ended(), called as each pass of the swap ends (edge_swapper.hpp).
};

/// Optional: a view whose Edge is the edge's vertex pair, so that an edge deleted and made
/// again has the same key (unlike a handle, which dies with its edge), says so with
/// `static constexpr bool kEdgesAreVertexPairs = true` and makes Edge hashable (std::hash).
/// The swap then notes when it deletes each edge and tells a listed or queued edge deleted
/// since by that, as it tells a dead handle by is_live: the same work on both kinds of view.
template <typename V>
concept NamesEdgesByVertices = requires { requires V::kEdgesAreVertexPairs; };

}  // namespace meshswap::swap
