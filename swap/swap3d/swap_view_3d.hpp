#pragma once
// SwapView3D: all that the 3D swap asks of a mesh (one implementation per linkage and per
// database). Which swaps happen, and in which order, depends only on the answers about the
// mesh itself (vertices and their input order, coordinates, cells, classification), never on
// handle values or a database's order of listing: every view of one mesh gives the same
// output cells. Scope as in swap2d/edge_swap_view.hpp.
//
// Keys: Face, Cell and Vertex are values the view gives and takes back, compared with ==;
// a Face (and a Cell, where the view numbers none densely) is hashable (std::hash). A face
// need not be stored: a derived key will do, e.g. its sorted vertices, found again through
// the cells around them (tests/swap/derived_key_view.hpp). A database may reuse a deleted
// cell's or face's id: the kernel asks is_live() of every face it takes from its queue and
// checks the key it was queued with, and what it keeps per cell (quality, birth) is set
// again for each new cell a replacement returns.
#include <array>
#include <concepts>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "support/huge_pages.hpp"

namespace meshswap::swap {

template <typename V>
concept SwapView3D = requires(V& v, const V& cv, typename V::Face f, typename V::Cell c, typename V::Vertex x,
                              typename V::Model m, std::span<const typename V::Cell> old_cells,
                              std::span<const std::array<typename V::Vertex, 4>> new_cells) {
  { std::hash<typename V::Cell>{}(c) } -> std::convertible_to<std::size_t>;
  /// The in-scope faces, in any order (the kernel sorts them): a large array (a pass's list is
  /// as long as the mesh).
  { v.faces_in_scope() } -> std::same_as<LargeVector<typename V::Face>>;
  { cv.in_scope(f) } -> std::same_as<bool>;
  { cv.is_live(f) } -> std::same_as<bool>;
  /// The cells on the face's two sides; is_cell() is false for the missing one on the boundary.
  { cv.face_cells(f) } -> std::same_as<std::array<typename V::Cell, 2>>;
  { cv.is_cell(c) } -> std::same_as<bool>;
  /// Positively oriented; face i is opposite vertex i.
  { cv.cell_vertices(c) } -> std::same_as<std::array<typename V::Vertex, 4>>;
  { cv.cell_faces(c) } -> std::same_as<std::array<typename V::Face, 4>>;
  { cv.coords(x) } -> std::same_as<std::array<double, 3>>;
  /// The vertex's place in the mesh's input (0, 1, 2 ...). The kernel orders its work by
  /// these places alone (support/vertex_tuple_order.hpp), never by handles or by the order
  /// faces_in_scope lists: so databases that list the input's vertices in its order give the
  /// same output cells.
  { cv.input_order(x) } -> std::convertible_to<std::uint32_t>;
  /// Classification: the face's model entity, the dimension of a model entity (2: a model
  /// face; 3: a region), the cell's region. Model values compare equal for the same entity.
  { cv.face_model(f) } -> std::same_as<typename V::Model>;
  { cv.model_dim(m) } -> std::same_as<int>;
  { cv.cell_region(c) } -> std::same_as<typename V::Model>;
  /// Deletes old_cells and the faces inside the cavity, creates new_cells on the old cells'
  /// region; new boundary faces (a boundary reconfiguration) go on new_boundary. Whole or
  /// not at all. Returns the new cells, in order, each with its vertices in the order given.
  { v.replace_cells(old_cells, new_cells, m) } -> std::same_as<std::vector<typename V::Cell>>;
};

/// Optional: a view whose vertices (cells, faces) are numbered 0, 1, 2 ... up to about their
/// count says so with vertex_index (cell_index, face_index), and the kernel keeps its
/// per-vertex (per-cell, per-face) data in arrays rather than hash maps. A cell's or a face's
/// number may be reused once it is gone.
template <typename V>
concept DenselyNumbersVertices = requires(const V& cv, typename V::Vertex x) {
  { cv.vertex_index(x) } -> std::convertible_to<std::size_t>;
};
template <typename V>
concept DenselyNumbersCells = requires(const V& cv, typename V::Cell c) {
  { cv.cell_index(c) } -> std::convertible_to<std::size_t>;
};
template <typename V>
concept DenselyNumbersFaces = requires(const V& cv, typename V::Face f) {
  { cv.face_index(f) } -> std::convertible_to<std::size_t>;
};

/// Optional: a view that can ask for the memory later reads will touch to be fetched into the
/// cache (__builtin_prefetch: a hint, which reads nothing and changes nothing), so that the
/// kernel may fetch a few pops ahead: prefetch_face(f), what is_live(f) and face_cells(f)
/// read (and face_vertices(f), if the view has it); prefetch_cells_of(f), reading only that,
/// what those cells' cell_vertices and cell_faces read; prefetch_vertex(x), what coords(x)
/// reads.
template <typename V>
concept PrefetchesAhead = requires(const V& cv, typename V::Face f, typename V::Vertex x) {
  cv.prefetch_face(f);
  cv.prefetch_cells_of(f);
  cv.prefetch_vertex(x);
};

/// Optional: a view that gives a face's three vertices itself, face_vertices(f) (in any
/// order), spares the kernel finding them through a cell of the face: one read of the face's
/// own record instead of two of the cell's, where a pass walks every face.
template <typename V>
concept ListsFaceVertices = requires(const V& cv, typename V::Face f) {
  { cv.face_vertices(f) } -> std::convertible_to<std::array<typename V::Vertex, 3>>;
};

/// Optional: a view whose face keys remember a cell they were made from (a hint) says, with
/// key_outlived(f), that this cell no longer holds the face (it is gone, or its memory holds
/// another cell): the face, if it lives, has a tet newer than the key. The worst-first passes
/// then drop a face's entry without looking the face up, as they would drop it as
/// stale after looking (swapper3d.hpp, is_stale); the sweeps with recursion skip a listed
/// face so, as it was tried again after that tet went (tried_since_listed).
template <typename V>
concept TellsOutlivedKeys = requires(const V& cv, typename V::Face f) {
  { cv.key_outlived(f) } -> std::same_as<bool>;
};

/// Optional: a view whose Face is the face's vertex set, so that a face deleted and made again
/// has the same key (unlike a handle, which dies with its face), says so with
/// `static constexpr bool kFacesAreVertexSets = true`. The sweeps without recursion then skip
/// a listed face deleted since the list was made, as they skip a dead handle (is_live): the
/// same work on both kinds of view.
template <typename V>
concept NamesFacesByVertices = requires { requires V::kFacesAreVertexSets; };

/// Optional: a view that can list the cells around a vertex, for_each_cell_around(x, fn),
/// lets the worst-first passes hold back the faces that cannot be tried (swapper3d.hpp).
template <typename V>
concept EnumeratesCellsAround = requires(const V& cv, typename V::Vertex x) {
  cv.for_each_cell_around(x, [](typename V::Cell) {});
};

}  // namespace meshswap::swap
