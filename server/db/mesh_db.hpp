#pragma once
// MeshDb: meshswap's own mesh database, a simplicial mesh in compact arrays.
//
//   dim 2: vertices, edges (the facets), triangles (the cells)
//   dim 3: vertices, triangles (the facets), tetrahedra (the cells); edges are not stored
//
// Per cell: its dim+1 vertices (positively oriented) and its dim+1 facets, facet i opposite
// vertex i. Per facet: its dim vertices and the cells on its two sides (kNone where there is
// no cell). Per vertex: coordinates and the cells that contain it, in no particular order (each
// cell knows its place in its vertices' lists, so it leaves them in O(1) whatever the degree).
// Every entity carries a classification (a ModelIndex into model()).
//
// Two faces of the same API:
//  - checked calls on Handles (what the IDL exposes): stale or foreign handles are DbErrors;
//  - unchecked slot-level reads for the native swap view (the hot path), on live slots only.
//
// Creation and deletion follow the paper's order: a cell is created on existing or new
// facets (found by vertex set, so a facet is never duplicated); a facet is deleted only after
// its cells, a vertex only after every facet and cell on it.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "db/entity_sets.hpp"
#include "db/facet_index.hpp"
#include "db/geom_model.hpp"
#include "db/handle.hpp"
#include "db/slots.hpp"
#include "db/tag_store.hpp"
#include "support/coordinates.hpp"
#include "support/huge_pages.hpp"

namespace meshswap::db {

/// An iteration over entities of one type (and optionally topology), of the whole mesh or of
/// one set. Survives deletion of any entity, the next one included: dead entities are skipped.
struct EntityIterator {
  EntityType type = EntityType::vertex;
  std::optional<Topology> topology;
  bool over_set = false;
  std::uint32_t cursor = 0;        // next slot (whole mesh) or next member position (set)
  std::vector<Handle> members;     // the set's members when the iteration began
};

class MeshDb {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  explicit MeshDb(int dim);

  int dim() const { return dim_; }
  GeomModel& model() { return model_; }
  const GeomModel& model() const { return model_; }
  EntitySets& sets() { return sets_; }
  TagStore& tags() { return tags_; }
  /// Elements below the facets (3D lines, points), on vertex slots; kept for file round trips.
  std::vector<io::LowerElements>& lower_elements() { return lower_; }
  const std::vector<io::LowerElements>& lower_elements() const { return lower_; }
  const TagStore& tags() const { return tags_; }

  EntityType facet_type() const { return type_of_dimension(dim_ - 1); }
  EntityType cell_type() const { return type_of_dimension(dim_); }
  int cell_size() const { return dim_ + 1; }
  int facet_size() const { return dim_; }

  // ---- checked calls on handles -----------------------------------------------------------
  bool is_live(Handle h) const {  // inline, as check(): every call on handles asks
    const EntityType k = h.kind();
    if (k != EntityType::vertex && k != facet_type() && k != cell_type()) return false;
    return slots_of(k).live(h);
  }
  /// Throws invalid_entity_handle naming call when h is not a live entity.
  void check(Handle h, const char* call) const {
    if (!is_live(h)) [[unlikely]] throw_not_live(h, call);
  }
  std::uint32_t count(EntityType type) const;
  Topology topology(Handle h) const;

  Handle create_vertex(const std::array<double, 3>& xyz, ModelIndex cls);
  std::array<double, 3> coords(Handle vertex) const;
  std::pair<Handle, CreationStatus> create_facet(std::span<const Handle> vertices, ModelIndex cls);
  std::pair<Handle, CreationStatus> create_cell(std::span<const Handle> vertices, ModelIndex cls);
  void delete_entity(Handle h);

  /// iMesh getEntAdj: the entities of type target adjacent to h, in a fixed order
  /// (a cell's vertices and facets in local order; a facet's cells by side; a vertex's cells
  /// as stored, its facets in order of first appearance among them).
  std::vector<Handle> adjacent(Handle h, EntityType target) const;
  /// The same, appended to out (no allocation once out has grown: for block calls).
  void append_adjacent(Handle h, EntityType target, std::vector<Handle>& out) const;
  /// The same as handle values (the IDL's Ids), for the interfaces' answers.
  void append_adjacent_values(Handle h, EntityType target, std::vector<std::uint64_t>& out) const;

  ModelIndex classification(Handle h) const;
  void set_classification(Handle h, ModelIndex cls);

  EntityIterator begin_iteration(Handle set, EntityType type, std::optional<Topology> topology);
  /// The next live entity, or false at the end (the TSTT rule).
  bool next(EntityIterator& it, Handle& out) const;
  /// Every entity next() would still give, in its order, appended to out; the iteration ends.
  void drain(EntityIterator& it, std::vector<Handle>& out) const;

  Handle create_set() { return sets_.create(); }
  void destroy_set(Handle set);
  void add_to_set(Handle set, Handle entity);
  void remove_from_set(Handle set, Handle entity);
  bool set_contains(Handle set, Handle entity) const;
  /// Live members (root set: every entity of the mesh, vertices, facets, cells).
  std::vector<Handle> set_members(Handle set);

  /// Every violated invariant, one line each; empty when the mesh is valid.
  std::vector<std::string> problems() const;
  bool is_valid() const { return problems().empty(); }

  // ---- unchecked slot-level access (native view): slots must be live ----------------------
  const SlotAllocator& vertex_slots() const { return vslots_; }
  const SlotAllocator& facet_slots() const { return fslots_; }
  const SlotAllocator& cell_slots() const { return cslots_; }
  const double* vertex_xyz(std::uint32_t v) const { return xyz_.data() + 3 * std::size_t{v}; }
  /// x,y,z of every vertex slot, dead ones included (their values are unspecified).
  std::span<const double> coordinates() const { return xyz_; }
  const std::vector<std::uint32_t>& vertex_cells(std::uint32_t v) const { return vcells_[v]; }
  const std::array<std::uint32_t, 4>& cell_vertices(std::uint32_t c) const { return cverts_[c]; }
  const std::array<std::uint32_t, 4>& cell_facets(std::uint32_t c) const { return cfacets_[c]; }
  const std::array<std::uint32_t, 3>& facet_vertices(std::uint32_t f) const { return fverts_[f]; }
  const std::array<std::uint32_t, 2>& facet_cells(std::uint32_t f) const { return fcells_[f]; }
  ModelIndex vertex_class(std::uint32_t v) const { return vcls_[v]; }
  ModelIndex facet_class(std::uint32_t f) const { return fcls_[f]; }
  ModelIndex cell_class(std::uint32_t c) const { return ccls_[c]; }
  /// The facet with exactly these vertex slots, or kNone. While the index has lapsed and
  /// every facet is on a cell, it is found among the cells of its first vertex instead.
  std::uint32_t find_facet(const std::uint32_t* vertices) const;
  /// Stops keeping the index of facets by vertices and frees it, until a lookup needs it
  /// (find_facet, create_facet_slot, createEnt, problems()), which rebuilds it from the live
  /// facets, O(facets). For a run of cavity replacements that never looks a facet up: the
  /// native swap, whose cavities find their facets among their own (create_cell_slot_among),
  /// and Mesh.replaceCavities, whose checks find facets on cells (find_facet).
  void let_facet_index_lapse();
  /// Live facets on no cell (made alone by createEnt, or left by deleteEnt of their cells).
  std::uint32_t facets_on_no_cell() const { return cell_less_facets_; }
  /// The vertex slots of facet i of a cell with these vertices, in the outward orientation
  /// (3D: the remaining vertex is behind; 2D: the cell is on the left). Inline: the
  /// replacements and the cavity checks ask for it for every facet of every cell they make.
  static std::array<std::uint32_t, 3> facet_of_cell(int dim, const std::array<std::uint32_t, 4>& cell, int i) {
    // Facet i of a positive tet (0 1 2 3) or of a counter-clockwise triangle (0 1 2).
    constexpr int kTetFacet[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    constexpr int kTriFacet[3][2] = {{1, 2}, {2, 0}, {0, 1}};
    if (dim == 3) return {cell[kTetFacet[i][0]], cell[kTetFacet[i][1]], cell[kTetFacet[i][2]]};
    return {cell[kTriFacet[i][0]], cell[kTriFacet[i][1]], kNone};
  }

  std::uint32_t create_vertex_slot(const double* xyz, ModelIndex cls);
  /// Takes over `xyz` (3 per vertex, owned or borrowed) as the coordinates of the vertices
  /// to come, which create_vertex_slot_in_place then makes in order. Borrowed coordinates
  /// stay the lender's until a vertex is created beyond them (then they are copied).
  /// Precondition: no vertex slot yet.
  void take_coordinates(swap::Coordinates xyz);
  /// A new vertex slot whose coordinates are already in place (take_coordinates); DbError if
  /// there are none for it.
  std::uint32_t create_vertex_slot_in_place(ModelIndex cls);
  /// The facet on these vertex slots: found (already_existed), or created with this vertex
  /// order and classification.
  std::pair<std::uint32_t, CreationStatus> create_facet_slot(const std::uint32_t* vertices, ModelIndex cls);
  /// Creates the cell on these vertex slots, finding or creating its facets; new facets
  /// take new_facet_cls. Precondition: live, distinct vertices; no such cell yet.
  std::uint32_t create_cell_slot(const std::uint32_t* vertices, ModelIndex cls, ModelIndex new_facet_cls);
  /// Facets by vertex set, the few a cavity's new cells may be made on.
  using NearbyFacets = std::vector<std::pair<FacetIndex::Key, std::uint32_t>>;
  /// create_cell_slot inside a cavity: each facet of the cell is one of `nearby` or new (and
  /// then joins it); the whole mesh's facet index is not searched. Precondition: no facet
  /// but those of `nearby` has the vertices of a facet of the cell (the cavity touches no
  /// facet outside it: what cavity_check.hpp checks of a cavity from outside).
  std::uint32_t create_cell_slot_among(const std::uint32_t* vertices, ModelIndex cls, ModelIndex new_facet_cls,
                                       NearbyFacets& nearby);
  /// create_cell_slot for a build that has matched the cells' facets itself (by sorting
  /// them: db::from_mesh_data): the cell's facet i is run_facet[runs[i]], or, where that is
  /// still kNone (the run's first cell), a new facet made there as create_cell_slot would
  /// make it. No facet is looked up; the facet index must have lapsed. Precondition: runs
  /// name the cells' facets rightly (one run a vertex set, each on at most two cells).
  std::uint32_t create_cell_slot_by_runs(const std::uint32_t* vertices, ModelIndex cls, ModelIndex new_facet_cls,
                                         const std::uint32_t* runs, std::span<std::uint32_t> run_facet);
  void delete_cell_slot(std::uint32_t c);
  void delete_facet_slot(std::uint32_t f);
  void reserve(std::size_t vertices, std::size_t facets, std::size_t cells);
  /// Room in each live vertex's list of cells for as many as `cells` (dim+1 vertex slots per
  /// cell) puts on it, so that creating those cells regrows no list. Indices past the
  /// vertices are ignored (creating such a cell fails on its own).
  void reserve_cells_at_vertices(std::span<const std::uint32_t> cells);
  /// Exact orientation (+1, 0, -1) of a would-be cell on these vertex slots.
  int orientation_of(const std::uint32_t* vertices) const;

 private:
  /// A vertex slot, the arrays grown to hold it; its coordinates are the caller's to set.
  std::uint32_t new_vertex_slot(ModelIndex cls);
  std::uint32_t new_facet_slot(const std::uint32_t* vertices, const FacetIndex::Key& key, ModelIndex cls);
  /// The facet index, rebuilt first if it lapsed.
  const FacetIndex& facet_index() const;
  template <typename FacetOf>
  std::uint32_t make_cell_slot(const std::uint32_t* vertices, ModelIndex cls, FacetOf facet_of);
  void attach_cell_to_facet(std::uint32_t f, std::uint32_t c);
  /// find_facet without the index: precondition, every live facet is on a cell.
  std::uint32_t find_facet_on_cells(const std::uint32_t* vertices) const;
  void detach_cell_from_vertex(std::uint32_t c, int corner);
  std::vector<std::uint32_t> vertex_slots_of(std::span<const Handle> vertices, std::size_t expected,
                                             const char* call) const;
  const SlotAllocator& slots_of(EntityType type) const {
    if (type == EntityType::vertex) return vslots_;
    if (type == facet_type()) return fslots_;
    return cslots_;
  }
  [[noreturn]] void throw_not_live(Handle h, const char* call) const;
  template <typename Out>  // std::vector of Handle or of std::uint64_t
  void append_adjacent_to(Handle h, EntityType target, Out& out) const;
  /// Whether the iteration's type is stored and its topology that type's (else it is empty).
  bool iterates_anything(const EntityIterator& it) const;
  void check_classification(ModelIndex cls, const char* call) const;
  void problems_of_cells(std::vector<std::string>& out) const;
  void problems_of_facets(std::vector<std::string>& out) const;
  void problems_of_vertices(std::vector<std::string>& out) const;

  int dim_;
  GeomModel model_;
  EntitySets sets_;
  TagStore tags_;
  std::vector<io::LowerElements> lower_;

  SlotAllocator vslots_{EntityType::vertex};
  swap::Coordinates xyz_;
  swap::LargeVector<ModelIndex> vcls_;
  swap::LargeVector<std::vector<std::uint32_t>> vcells_;
  swap::LargeVector<std::uint32_t> vfacet_uses_;  // facets (with or without cells) naming the vertex

  SlotAllocator fslots_;
  swap::LargeVector<std::array<std::uint32_t, 3>> fverts_;
  swap::LargeVector<std::array<std::uint32_t, 2>> fcells_;
  swap::LargeVector<ModelIndex> fcls_;
  // Every live facet by its vertices, while facet_index_current_; empty while it has lapsed
  // (let_facet_index_lapse). Rebuilt by the const lookups, hence mutable.
  mutable FacetIndex facet_index_;
  mutable bool facet_index_current_ = true;
  // Invariant: the number of live facets on no cell (also, for a moment, inside a cavity
  // replacement).
  std::uint32_t cell_less_facets_ = 0;

  SlotAllocator cslots_;
  swap::LargeVector<std::array<std::uint32_t, 4>> cverts_;
  swap::LargeVector<std::array<std::uint32_t, 4>> cfacets_;
  swap::LargeVector<std::array<std::uint32_t, 4>> cvpos_;  // cvpos_[c][i]: where c is in vcells_[cverts_[c][i]]
  swap::LargeVector<ModelIndex> ccls_;
};

}  // namespace meshswap::db
