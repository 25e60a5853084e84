#pragma once
// CgalEntities3: a CgalMesh3 (cgal_mesh_3.hpp) with the IDL's handles on it, the state that
// the Mesh, Model and Relations interfaces over CGAL share (cgal_idl_3.hpp).
//
// CGAL stores no facets and reuses a deleted cell's memory; the IDL's handles are opaque
// 64-bit values that never name another entity once theirs is gone. So:
//
//   handle      kind (top byte) | number
//   vertex      1 | its input place + 1            (CGAL never deletes a vertex in a swap)
//   facet       2 | its entry in the facet table + 1: the table gives a facet a number the
//                   first time one is asked of it, and retires the number when a
//                   replacement deletes the facet (a facet made again later, on the same
//                   vertices, gets a new number)
//   cell        3 | its CGAL time stamp + 1: CGAL stamps every cell it makes with a new
//                   number, so a reused cell's memory carries another stamp
//   root set    4 | 1
//   model       the model entity's place in the GeomModel + 1 (the Model interface's own
//               handles: db::GeomModel, as on meshswap's database)
//
// The facets of the mesh are the facets of the complex's cells; the cells are the complex's.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "cgal_mesh_3.hpp"
#include "cgal_view_3d.hpp"
#include "db/geom_model.hpp"

namespace meshswap::cgal {

class CgalEntities3 {
 public:
  using View = CgalView3D<Complex3>;
  using Vertex = View::Vertex;
  using Cell = View::Cell;
  using Face = View::Face;
  using Model = View::Model;
  using Id = std::uint64_t;

  enum class Kind : std::uint8_t { none = 0, vertex = 1, facet = 2, cell = 3, set = 4 };
  static constexpr Id kRootSet = (Id{4} << 56) | 1;
  static Kind kind_of(Id h) { return static_cast<Kind>(h >> 56); }

  /// Throws std::invalid_argument when CGAL refuses the data (cgal::load).
  explicit CgalEntities3(const io::MeshData& data);
  CgalEntities3(const CgalEntities3&) = delete;
  CgalEntities3& operator=(const CgalEntities3&) = delete;

  CgalMesh3& mesh() { return *mesh_; }
  const CgalMesh3& mesh() const { return *mesh_; }
  View& view() { return view_; }
  const View& view() const { return view_; }
  const db::GeomModel& model() const { return model_; }

  // ---- handles <-> CGAL ---------------------------------------------------------------------
  Id vertex_id(Vertex v) const { return tagged(Kind::vertex, v->time_stamp() - 1); }
  Id cell_id(Cell c);
  Id facet_id(const Face& f);
  /// The live entity of the handle, or a DbError(invalid_entity_handle) naming `call`.
  Vertex vertex(Id h, const char* call) const;
  Cell cell(Id h, const char* call) const;
  Face facet(Id h, const char* call) const;
  bool is_live(Id h) const;

  // ---- classification ---------------------------------------------------------------------
  /// The model handle (0: none) of a model entity of the view, and back.
  Id model_handle(const Model& m) const;
  /// 0 gives the "no model face" value (patch 0); another handle must name a model face
  /// that is one of the complex's surface patches.
  Model model_face(Id handle, const char* call) const;
  /// The entity's model handle (0 for none).
  Id classification(Id h, const char* call) const;

  // ---- listing ----------------------------------------------------------------------------
  std::vector<Id> vertices();
  std::vector<Id> facets();  // each facet of the complex's cells once
  std::vector<Id> cells();

  /// A cavity's replacement, as the view makes it: the facets of old_cells that no new cell
  /// has go (their numbers retired), the old cells' stamps are forgotten. Returns the new cells.
  std::vector<Cell> replace(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 4>> new_cells,
                            const Model& new_boundary);

 private:
  static Id tagged(Kind k, std::uint64_t number) { return (Id{static_cast<std::uint8_t>(k)} << 56) | (number + 1); }
  static std::uint64_t number_of(Id h) { return (h & ((Id{1} << 56) - 1)) - 1; }
  bool live_cell(std::uint64_t stamp) const;
  std::optional<std::size_t> live_facet(std::uint64_t number) const;

  std::unique_ptr<CgalMesh3> mesh_;
  View view_;
  db::GeomModel model_;
  std::vector<Id> region_handles_, patch_handles_;  // by subdomain / surface patch index
  std::vector<Cell> cell_of_stamp_;                 // Cell() where none (or gone)
  std::vector<Face> facet_of_number_;
  std::vector<std::uint8_t> facet_retired_;
  std::unordered_map<Face, std::uint64_t> number_of_facet_;  // live facets that have a number
};

}  // namespace meshswap::cgal
