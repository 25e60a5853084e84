#pragma once
// CgalEntities3: a CgalMesh3 (cgal_mesh_3.hpp) with the IDL's handles on it (cgal_handles.hpp),
// what the Mesh, Model and Relations interfaces over CGAL (cgal_idl.hpp) serve in 3D.
//
// CGAL stores no facets and reuses a deleted cell's memory; the IDL's handles never name
// another entity once theirs is gone. So:
//
//   vertex  its input place (CGAL never deletes a vertex in a swap)
//   facet   its entry in a facet table: the table numbers a facet the first time one asks
//           of it, and retires the number when a replacement deletes the facet (a facet made
//           again later, on the same vertices, gets a new number)
//   cell    a serial, given the first time one asks of the cell and kept by its time stamp
//           (CGAL gives a cell made in a deleted cell's memory that cell's stamp again: the
//           serial is forgotten when its cell goes, so an old handle finds none, or another)
//   model   the model entity's place in the GeomModel + 1 (the Model interface's handles, as
//           on meshswap's database)
//
// The facets of the mesh are the facets of the complex's cells; the cells are the complex's.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cgal_entity_table.hpp"
#include "cgal_mesh_3.hpp"
#include "cgal_view_3d.hpp"
#include "mesh.capnp.h"

namespace meshswap::cgal {

class CgalEntities3 : public CgalEntityTable<CgalMesh3, CgalView3D<Complex3>::Cell, CgalView3D<Complex3>::Face> {
 public:
  static constexpr int kDim = 3;
  using Mesh = CgalMesh3;
  using View = CgalView3D<Complex3>;
  using Vertex = View::Vertex;
  using Cell = View::Cell;
  using Face = View::Face;
  using Model = View::Model;
  using NewCell = std::array<Vertex, 4>;

  /// Throws std::invalid_argument when CGAL refuses the data (cgal::load).
  explicit CgalEntities3(const io::MeshData& data);
  CgalEntities3(const CgalEntities3&) = delete;
  CgalEntities3& operator=(const CgalEntities3&) = delete;

  View& view() { return view_; }

  // ---- handles <-> CGAL (the rest: CgalEntityTable) -----------------------------------------
  Id vertex_id(Vertex v) const { return tagged(Kind::vertex, v->time_stamp() - 1); }
  Id cell_id(Cell c);
  std::array<double, 3> coords(Vertex v) const { return view_.coords(v); }

  // ---- classification -----------------------------------------------------------------------
  /// The entity's model handle (0 for none).
  Id classification(Id h, const char* call) const;
  /// A cavity's newBoundaries entry: 0, or a model face that is one of the complex's surface
  /// patches.
  Model model_face(Id handle, const char* call) const;

  // ---- listing and adjacency (idl/mesh.capnp's getEntAdj) -----------------------------------
  std::vector<Id> facets();  // each facet of the complex's cells once
  std::vector<Id> cells();
  /// A cell: its vertices (CGAL's order, positive) or facets (facet i opposite vertex i). A
  /// facet: its vertices in rising input place (reversed when its one cell sees them from
  /// inside) or its cells (the one it faces out of first). A vertex: the cells around it.
  void adjacent(Id entity, idl::EntityType type, std::vector<Id>& out, const char* call);

  /// Checks the cavity whole (cgal_cavity_check_3.hpp: a DbError naming `where`), then
  /// replaces it: the facets of old_cells that no new cell has go (their numbers retired).
  /// The new cells' handles, and their facets' (4 each), are appended to cells and facets.
  void apply_cavity(std::span<const Cell> old_cells, std::span<const NewCell> new_cells, const Model& new_boundary,
                    const std::string& where, std::vector<Id>& cells, std::vector<Id>& facets);

 private:
  Id model_handle(const Model& m) const;

  View view_;
  std::vector<Id> region_handles_, patch_handles_;  // by subdomain / surface patch index - 1
  std::vector<std::uint64_t> serial_of_stamp_;      // 0: none (yet, or its cell is gone)
};

}  // namespace meshswap::cgal
