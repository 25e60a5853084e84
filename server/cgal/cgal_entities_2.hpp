#pragma once
// CgalEntities2: a CgalMesh2 (cgal_mesh_2.hpp) with the IDL's handles on it (cgal_handles.hpp),
// what the Mesh, Model and Relations interfaces over CGAL (cgal_idl.hpp) serve in 2D.
//
//   vertex  its input place (the vertex info)
//   edge    its entry in an edge table (CGAL stores no edges): numbered the first time one
//           asks of it, the number retired when a flip deletes the edge
//   face    a serial number kept in the face info, given the first time one asks of the
//           face: CGAL makes a reused face's info anew (serial 0), so an old handle finds
//           another serial there and is stale
//   model   the model entity's place in the GeomModel + 1, as in 3D
//
// The mesh's cells are the faces of region != 0; its edges are theirs. A 2D swap is an edge
// flip: a cavity is two faces of one region on a free edge, replaced by the two faces on the
// quadrilateral's other diagonal (CgalView2D::replace_cells).
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cgal_entity_table.hpp"
#include "cgal_mesh_2.hpp"
#include "cgal_view_2d.hpp"
#include "mesh.capnp.h"

namespace meshswap::cgal {

class CgalEntities2 : public CgalEntityTable<CgalMesh2, CgalView2D::Cell, CgalView2D::Edge> {
 public:
  static constexpr int kDim = 2;
  using Mesh = CgalMesh2;
  using View = CgalView2D;
  using Vertex = View::Vertex;
  using Cell = View::Cell;
  using Face = View::Edge;  // the facets of a 2D mesh are its edges
  using Model = int;        // a 2D flip makes no new boundary: always 0
  using NewCell = std::array<Vertex, 3>;

  /// Throws std::invalid_argument when CGAL refuses the data (cgal::load).
  explicit CgalEntities2(const io::MeshData& data);
  CgalEntities2(const CgalEntities2&) = delete;
  CgalEntities2& operator=(const CgalEntities2&) = delete;

  View& view() { return view_; }

  // ---- handles <-> CGAL (the rest: CgalEntityTable) -----------------------------------------
  Id vertex_id(Vertex v) const { return tagged(Kind::vertex, v->info()); }
  Id cell_id(Cell c);
  std::array<double, 3> coords(Vertex v) const { return view_.coords(v); }

  Id classification(Id h, const char* call) const;
  /// 0 only: a DbError(not_supported) for a model edge, since a flip never makes boundary.
  Model model_face(Id handle, const char* call) const;

  std::vector<Id> facets();
  std::vector<Id> cells();
  /// A face: its vertices (counter-clockwise) or edges (edge i opposite vertex i). An edge:
  /// its vertices in rising input place (reversed when its one face lies on their right) or
  /// its faces (the one on their left first). A vertex: the faces around it.
  void adjacent(Id entity, idl::EntityType type, std::vector<Id>& out, const char* call);

  /// Checks the cavity is an edge flip that keeps the mesh valid (a DbError naming `where`),
  /// then flips it. The new faces' handles and their edges' (3 each) are appended.
  void apply_cavity(std::span<const Cell> old_cells, std::span<const NewCell> new_cells, const Model& new_boundary,
                    const std::string& where, std::vector<Id>& cells, std::vector<Id>& facets);

 private:
  void check_flip(std::span<const Cell> old_cells, std::span<const NewCell> new_cells, const std::string& where);

  View view_;
  std::vector<Id> region_handles_, edge_model_handles_;  // by face region / edge model - 1
};

}  // namespace meshswap::cgal
