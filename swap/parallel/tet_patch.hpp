#pragma once
// TetPatch: some cells of a TetSoup copied into dense local arrays, as a SwapView3D that one
// thread swaps on its own (patch_rounds.hpp). Nothing in it is shared: several patches of one
// soup are swapped at once, each by its own Swapper3D.
//
//   vertex v: its soup vertex (input_order: the kernel's order is the soup's), coordinates,
//             hot (its faces are in scope)
//   cell c:   4 vertices, 4 faces (face i opposite vertex i), region, its soup id, live
//   face f:   sorted vertices, the cells on its two sides (kNone where none), the model the
//             kernel sees, the model it goes back to the soup with, live
//
// A face with one cell here whose model is a region lies on a seam: its other cell is in
// another patch. The kernel must leave it alone, so it sees it as a model face of its own
// (a negative model, one per seam face): never swapped, never reconnected with another.
//
//        patch A  |  patch B          seam faces: kept as they are this round; the next
//      ...  c ----+---- d  ...        round cuts the soup elsewhere, and works on them there
//
// A try of a face reads the same here as in the whole soup unless it reads the cells or the
// model of a seam face (face_cells, face_model): those reads are noted, and the seam's
// vertices want another try in a later round (emit_unsettled).
//
// Scope: a face is in scope while one of its vertices is hot; the vertices of every cell a
// swap makes become hot, so that every face a swap may have changed the tries of is tried
// again, as the serial kernel tries again what a swap touched.
//
// Slots are reused, as a database's are: a dead cell's by the next cell made; a dead face's
// by a later face, under a new generation, so that a Face kept from before names no live
// face (is_live: false).
#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "parallel/swap_log.hpp"
#include "parallel/tet_soup.hpp"
#include "support/huge_pages.hpp"

namespace meshswap::swap {

class TetPatch {
 public:
  using Vertex = std::uint32_t;
  using Cell = std::uint32_t;
  using Face = std::uint64_t;  // generation << 32 | slot
  using Model = std::int32_t;
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};

  /// The soup's vertex -> this patch's vertex, kNone where none: one per thread, as long as
  /// the soup's vertices, left all kNone again by every build.
  using VertexMap = std::vector<std::uint32_t>;

  /// An empty patch, to load(): one per thread, whose memory each load takes again.
  TetPatch() = default;
  /// Becomes the patch of the soup's cells `members` (soup cell numbers, each once). The
  /// vertices flagged in `unsettled` (by soup vertex) are hot, or all where `unsettled` is
  /// empty.
  void load(const TetSoup& soup, std::span<const std::uint32_t> members, std::span<const std::uint8_t> unsettled,
            VertexMap& map);

  // ---- SwapView3D -------------------------------------------------------------------------
  LargeVector<Face> faces_in_scope() const;
  bool in_scope(Face f) const {
    const auto& v = face(f).vertices;
    return (hot_[v[0]] | hot_[v[1]] | hot_[v[2]]) != 0;
  }
  bool is_live(Face f) const { return face(f).live != 0 && face(f).generation == (f >> 32); }
  std::array<Cell, 2> face_cells(Face f) const {
    note_if_seam(slot(f));
    return face(f).cells;
  }
  bool is_cell(Cell c) const { return c != kNone; }
  std::array<Vertex, 4> cell_vertices(Cell c) const { return cells_[c].vertices; }
  std::array<Face, 4> cell_faces(Cell c) const {
    const auto& f = cells_[c].faces;
    return {name(f[0]), name(f[1]), name(f[2]), name(f[3])};
  }
  std::array<double, 3> coords(Vertex v) const { return coords_[v]; }
  std::uint32_t input_order(Vertex v) const { return soup_vertex_[v]; }
  Model face_model(Face f) const {
    note_if_seam(slot(f));
    return face(f).model;
  }
  int model_dim(Model m) const { return m >= 0 ? (*model_dims_)[static_cast<std::size_t>(m)] : 2; }
  Model cell_region(Cell c) const { return cells_[c].region; }
  std::vector<Cell> replace_cells(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 4>> new_cells,
                                  Model new_boundary);
  // Dense numbers and face vertices (swap_view_3d.hpp's optional concepts).
  std::size_t vertex_index(Vertex v) const { return v; }
  std::size_t cell_index(Cell c) const { return c; }
  std::size_t face_index(Face f) const { return slot(f); }
  std::array<Vertex, 3> face_vertices(Face f) const { return face(f).vertices; }

  // ---- back to the soup -------------------------------------------------------------------
  /// Appends the live cells to `out`, in the order of their slots, named as in log().
  void emit_cells(TetSoup& out) const;
  /// The swaps made here, in order (swap_log.hpp: the cells they made named in the patch),
  /// handed over.
  SwapLog take_log() { return std::move(log_); }
  /// Appends the soup vertices whose faces want another try in a later round: those of every
  /// seam face a try read, and those on a seam of every cell a swap made. (A face of another
  /// patch, or left out of this one, with cells here around one of its edges has that edge
  /// on a seam face here: both its ends on the seam.)
  void emit_unsettled(std::vector<std::uint32_t>& out) const;

 private:
  using FaceSlot = std::uint32_t;
  struct PatchCell {
    std::array<Vertex, 4> vertices;
    std::array<FaceSlot, 4> faces;
    Model region;
    bool live;
    std::uint64_t id;  // its soup id, or SwapLog::kMadeInPatch | its place among the new cells
  };
  struct PatchFace {
    std::array<Vertex, 3> vertices;  // sorted
    std::array<Cell, 2> cells;
    Model model;       // what the kernel sees (a seam's own negative model)
    Model soup_model;  // what the soup gets back
    std::uint32_t generation;
    std::uint8_t live;
  };

  static FaceSlot slot(Face f) { return static_cast<FaceSlot>(f); }
  const PatchFace& face(Face f) const { return faces_[slot(f)]; }
  Face name(FaceSlot f) const { return (Face{faces_[f].generation} << 32) | f; }

  void add_vertices(const TetSoup& soup, std::span<const std::uint32_t> members, VertexMap& map);
  void add_cells_and_faces(const TetSoup& soup, std::span<const std::uint32_t> members, const VertexMap& map);
  void mark_seams();
  void note_if_seam(FaceSlot f) const {
    if (faces_[f].model < 0) [[unlikely]] seam_read_[f] = 1;
  }
  FaceSlot add_face(const std::array<Vertex, 3>& sorted, Model model);
  void kill_face(FaceSlot f);
  Cell add_cell(const PatchCell& cell);
  void log_swap(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 4>> new_cells, Model new_boundary);
  void attach(FaceSlot f, Cell c);

  // Faces by their sorted vertices while a patch loads: open addressing, linear probing, at
  // most half full.
  struct TableEntry {
    std::array<std::uint32_t, 3> key;
    FaceSlot face;
  };
  FaceSlot& face_slot(const std::array<std::uint32_t, 3>& key);

  const std::vector<int>* model_dims_ = nullptr;
  std::vector<TableEntry> table_;
  std::vector<std::uint32_t> soup_vertex_;
  std::vector<std::array<double, 3>> coords_;
  std::vector<std::uint8_t> hot_;                 // by vertex
  std::vector<std::uint8_t> on_seam_;             // by vertex: a vertex of a seam face
  mutable std::vector<std::uint8_t> seam_read_;   // by face: a seam face a try read
  std::vector<PatchCell> cells_;
  std::vector<PatchFace> faces_;
  std::vector<Cell> free_cells_;
  std::vector<FaceSlot> free_faces_;
  SwapLog log_;
  // replace_cells' working lists
  std::vector<FaceSlot> kept_, inner_, created_;
};

}  // namespace meshswap::swap
