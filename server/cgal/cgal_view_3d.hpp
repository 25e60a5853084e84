#pragma once
// CgalView3D: the 3D swap's view straight over a CGAL C3T3 (Mesh_complex_3_in_triangulation_3),
// in place, no copy (the "native" linkage on CGAL's database). Any C3T3 whose vertices and
// cells carry CGAL's time stamps (Mesh_3's do) will do: a user's Mesh_3 result as much as one
// loaded from a file (cgal_mesh_3.hpp).
//
//   the mesh       the cells of the complex (subdomain index != 0)
//   a face         a facet of a cell of the complex (cgal_keys_3.hpp: its vertices, a hint)
//   its cells      the complex's cells on its two sides; a side outside the complex (an
//                  infinite cell, or a finite cell not in the complex) is "no cell": the
//                  face is on the boundary
//   classification a facet with a surface patch index is on that model face (dim 2), any
//                  other on its cells' region (dim 3); a cell is on its subdomain
//   input order    a vertex's time stamp - 1 (CGAL stamps vertices 0, 1, 2 ... as it makes
//                  them, the infinite vertex first), which is the input's order for a mesh
//                  loaded in it; stamps are also the dense numbers of vertices and cells
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "cgal_cavity_3.hpp"
#include "cgal_keys_3.hpp"
#include "support/huge_pages.hpp"

namespace meshswap::cgal {

template <typename C3t3>
class CgalView3D {
  using Tr = typename C3t3::Triangulation;

 public:
  using Vertex = typename Tr::Vertex_handle;
  using Cell = typename Tr::Cell_handle;
  using Face = CgalFace<Vertex, Cell>;
  using Model = CgalModel<typename C3t3::Subdomain_index, typename C3t3::Surface_patch_index>;
  /// NamesFacesByVertices (swap_view_3d.hpp): a face's key is its vertices.
  static constexpr bool kFacesAreVertexSets = true;

  explicit CgalView3D(C3t3& c3t3) : c3t3_(c3t3), tr_(c3t3.triangulation()), cavity_(c3t3) {}

  /// Each facet of the complex's cells once: from its cell of lower address, or its one cell.
  swap::LargeVector<Face> faces_in_scope() {
    swap::LargeVector<Face> out;
    out.reserve(2 * c3t3_.number_of_cells_in_complex() + c3t3_.number_of_facets_in_complex());
    for (auto it = c3t3_.cells_in_complex_begin(); it != c3t3_.cells_in_complex_end(); ++it) {
      const Cell c = it;
      for (int i = 0; i < 4; ++i) {
        const Cell n = c->neighbor(i);
        if (!c3t3_.is_in_complex(n) || &*c < &*n) out.push_back(facet_key<Vertex, Cell>(c, i));
      }
    }
    return out;
  }
  bool in_scope(const Face&) const { return true; }
  /// TellsOutlivedKeys (swap_view_3d.hpp): the hint no longer a live cell holding the face.
  bool key_outlived(const Face& f) const { return at_hint(f) < 0; }
  bool is_live(const Face& f) const { return find(f).has_value(); }
  std::array<Cell, 2> face_cells(const Face& f) const {
    const auto at = find(f);
    if (!at) return {Cell(), Cell()};
    const Cell n = at->first->neighbor(at->second);
    return {in_complex_or_none(at->first), in_complex_or_none(n)};
  }
  bool is_cell(Cell c) const { return c != Cell(); }
  /// Positively oriented (CGAL's orientation of a finite cell); face i opposite vertex i.
  std::array<Vertex, 4> cell_vertices(Cell c) const { return {c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)}; }
  std::array<Face, 4> cell_faces(Cell c) const {
    return {facet_key<Vertex, Cell>(c, 0), facet_key<Vertex, Cell>(c, 1), facet_key<Vertex, Cell>(c, 2),
            facet_key<Vertex, Cell>(c, 3)};
  }
  /// ListsFaceVertices (swap_view_3d.hpp).
  std::array<Vertex, 3> face_vertices(const Face& f) const { return f.v; }
  std::array<double, 3> coords(Vertex v) const {
    const auto& p = v->point();
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
  std::uint32_t input_order(Vertex v) const { return static_cast<std::uint32_t>(v->time_stamp() - 1); }
  std::size_t vertex_index(Vertex v) const { return v->time_stamp(); }
  /// CGAL gives a cell made in a deleted cell's memory that cell's stamp: a number reused
  /// once its cell is gone, as DenselyNumbersCells allows.
  std::size_t cell_index(Cell c) const { return c->time_stamp(); }

  Model face_model(const Face& f) const {
    const auto at = find(f);
    const auto patch = at->first->surface_patch_index(at->second);
    if (patch != typename C3t3::Surface_patch_index()) return Model{2, {}, patch};
    const Cell c = c3t3_.is_in_complex(at->first) ? at->first : at->first->neighbor(at->second);
    return Model{3, c->subdomain_index(), {}};
  }
  int model_dim(const Model& m) const { return m.dim; }
  Model cell_region(Cell c) const { return Model{3, c->subdomain_index(), {}}; }

  std::vector<Cell> replace_cells(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 4>> new_cells,
                                  const Model& new_boundary) {
    last_searched_ = {};
    return cavity_.replace(old_cells, new_cells, new_boundary.patch);
  }

 private:
  Cell in_complex_or_none(Cell c) const { return c3t3_.is_in_complex(c) ? c : Cell(); }

  /// The facet as (cell, index): at the hint while it is a live cell holding the three
  /// vertices, else among the cells around them; nothing when they make no facet.
  std::optional<std::pair<Cell, int>> find(const Face& f) const {
    if (const int i = at_hint(f); i >= 0) return std::pair{f.hint, i};
    // The kernel asks of one face several times in a row (is_live, face_cells, face_model):
    // the last search's answer stands until the next replacement (~2% of Rand1's swap).
    if (!(last_searched_ == f.v)) {
      last_searched_ = f.v;
      last_found_ = search_around(f);
    }
    return last_found_;
  }
  /// The face's index in its hint while the hint is a live cell holding it, else -1.
  int at_hint(const Face& f) const {
    return f.hint != Cell() && tr_.tds().cells().is_used(f.hint) ? index_missing(f.hint, f) : -1;
  }
  /// The cells around f.v[0], from the one it names, across the facets holding it (its star
  /// is connected so), until one holds the other two. CGAL's per-cell mark keeps each
  /// visited once, and is cleared again before returning.
  std::optional<std::pair<Cell, int>> search_around(const Face& f) const {
    visited_.assign(1, f.v[0]->cell());
    visited_[0]->tds_data().mark_in_conflict();
    std::optional<std::pair<Cell, int>> found;
    for (std::size_t next = 0; next < visited_.size() && !found; ++next) {
      const Cell c = visited_[next];
      if (const int i = index_missing(c, f); i >= 0) {
        found = std::pair{c, i};
        break;
      }
      const int at = c->index(f.v[0]);
      for (int k = 0; k < 4; ++k) {
        const Cell n = c->neighbor(k);
        if (k == at || !n->tds_data().is_clear()) continue;
        n->tds_data().mark_in_conflict();
        visited_.push_back(n);
      }
    }
    for (Cell c : visited_) c->tds_data().clear();
    return found;
  }
  /// The index of c's one vertex not on f, or -1 when c does not hold f.
  static int index_missing(Cell c, const Face& f) {
    int missing = -1;
    for (int k = 0; k < 4; ++k) {
      const Vertex x = c->vertex(k);
      if (x == f.v[0] || x == f.v[1] || x == f.v[2]) continue;
      if (missing >= 0) return -1;
      missing = k;
    }
    return missing;
  }

  C3t3& c3t3_;
  Tr& tr_;
  CavityReplacement3<C3t3> cavity_;
  mutable std::vector<Cell> visited_;  // search_around's, kept for its memory
  mutable std::array<Vertex, 3> last_searched_{};  // the last face search_around looked for ...
  mutable std::optional<std::pair<Cell, int>> last_found_;  // ... and what it found
};

}  // namespace meshswap::cgal
