#pragma once
// DerivedKeyView3D: a MeshDb seen as a database that stores no faces would show it (CGAL's
// Triangulation_data_structure_3, whose facet is a cell and an index): a face is the sorted
// triple of its vertex slots, its cells are found through the cells around its vertices, its
// classification through one of its cells; a cell is its bare slot, which the database
// reuses once the cell is gone (no generation to tell the two apart). The kernel's contract
// (swap3d/swap_view_3d.hpp) allows all of that, so the swap must give the cells it gives on
// NativeView3D. Faces are listed from the cells, in the reverse of their slots: any order.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "db/native_view_3d.hpp"
#include "support/huge_pages.hpp"

namespace meshswap::testing {

struct FaceKey {
  std::array<std::uint32_t, 3> v{};  // vertex slots, rising
  bool operator==(const FaceKey&) const = default;
};

}  // namespace meshswap::testing

template <>
struct std::hash<meshswap::testing::FaceKey> {
  std::size_t operator()(const meshswap::testing::FaceKey& f) const {
    std::uint64_t h = f.v[0];
    h = h * 0x9E3779B97F4A7C15ull + f.v[1];
    h = h * 0x9E3779B97F4A7C15ull + f.v[2];
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

namespace meshswap::testing {

class DerivedKeyView3D {
 public:
  using Face = FaceKey;
  using Cell = std::uint32_t;
  using Vertex = std::uint32_t;
  using Model = db::ModelIndex;
  static constexpr Cell kNoCell = db::MeshDb::kNone;
  static constexpr bool kFacesAreVertexSets = true;  // swap_view_3d.hpp's NamesFacesByVertices

  explicit DerivedKeyView3D(db::MeshDb& db) : db_(db), native_(db, db.sets().root(), std::nullopt) {}

  /// Each face once: from the greater slot of its two cells (or its one cell).
  swap::LargeVector<Face> faces_in_scope() {
    swap::LargeVector<Face> out;
    for (std::uint32_t c = db_.cell_slots().size(); c-- > 0;) {
      if (!db_.cell_slots().live(c)) continue;
      for (int i = 0; i < 4; ++i) {
        const Face f = face_of(c, i);
        const auto cells = face_cells(f);
        const Cell other = cells[0] == c ? cells[1] : cells[0];
        if (other == kNoCell || other < c) out.push_back(f);
      }
    }
    return out;
  }
  bool in_scope(Face) const { return true; }
  bool is_live(Face f) const { return face_cells(f)[0] != kNoCell; }
  /// The live cells holding the face's three vertices (kNoCell for a missing side), found
  /// among the cells around its first vertex.
  std::array<Cell, 2> face_cells(Face f) const {
    std::array<Cell, 2> out{kNoCell, kNoCell};
    std::size_t found = 0;
    for (Cell c : db_.vertex_cells(f.v[0])) {
      const auto& cv = db_.cell_vertices(c);
      const auto has = [&](Vertex x) { return cv[0] == x || cv[1] == x || cv[2] == x || cv[3] == x; };
      if (has(f.v[1]) && has(f.v[2]) && found < 2) out[found++] = c;
    }
    return out;
  }
  bool is_cell(Cell c) const { return c != kNoCell; }
  std::array<Vertex, 4> cell_vertices(Cell c) const { return db_.cell_vertices(c); }
  std::array<Face, 4> cell_faces(Cell c) const { return {face_of(c, 0), face_of(c, 1), face_of(c, 2), face_of(c, 3)}; }
  std::array<double, 3> coords(Vertex v) const {
    const double* p = db_.vertex_xyz(v);
    return {p[0], p[1], p[2]};
  }
  std::uint32_t input_order(Vertex v) const { return v; }
  /// Through a cell of the face: its record of the facet opposite the vertex not on it.
  Model face_model(Face f) const {
    const Cell c = face_cells(f)[0];
    const auto& cv = db_.cell_vertices(c);
    for (std::size_t i = 0; i < 4; ++i) {
      if (cv[i] != f.v[0] && cv[i] != f.v[1] && cv[i] != f.v[2]) return db_.facet_class(db_.cell_facets(c)[i]);
    }
    return db_.facet_class(db_.cell_facets(c)[0]);  // not reached: a face has three of its cell's vertices
  }
  int model_dim(Model m) const { return db_.model().dim_of(m); }
  Model cell_region(Cell c) const { return db_.cell_class(c); }
  /// Dense numbers for cells and vertices (swap_view_3d.hpp): a cell's is reused once it is gone.
  std::size_t cell_index(Cell c) const { return c; }
  std::size_t vertex_index(Vertex v) const { return v; }
  std::vector<Cell> replace_cells(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 4>> new_cells,
                                  Model new_boundary) {
    std::vector<db::Handle> old;
    for (Cell c : old_cells) old.push_back(db_.cell_slots().handle(c));
    std::vector<Cell> made;
    for (db::Handle h : native_.replace_cells(old, new_cells, new_boundary)) made.push_back(h.index());
    for (Cell c : made) reused_ += std::find(old_cells.begin(), old_cells.end(), c) != old_cells.end();
    return made;
  }
  /// How many new cells took the id of a cell their own swap deleted (the test needs some).
  std::size_t reused_ids() const { return reused_; }

 private:
  Face face_of(Cell c, int i) const {
    const auto& cv = db_.cell_vertices(c);
    Face f;
    for (int j = 0, k = 0; j < 4; ++j) {
      if (j != i) f.v[static_cast<std::size_t>(k++)] = cv[static_cast<std::size_t>(j)];
    }
    std::sort(f.v.begin(), f.v.end());
    return f;
  }

  db::MeshDb& db_;
  db::NativeView3D native_;
  std::size_t reused_ = 0;
};

}  // namespace meshswap::testing
