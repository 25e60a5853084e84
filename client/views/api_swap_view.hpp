#pragma once
// ApiSwapView: the swap's view of a mesh seen only through the IDL's interfaces (ApiMesh) in
// the paper's call pattern (one entity per call), for either dimension; ApiView2D and
// ApiView3D (api_views.hpp) give it the names of the swap kernels' concepts. What it knows
// comes from a MeshMirror (mesh_mirror.hpp). A replacement is one Mesh.replaceCavities call,
// which the database checks whole and applies whole or not at all, as the native views do;
// on a database that does not offer that optional call (idl/mesh.capnp), the paper's
// createEnt and deleteEnt calls.
//
// Liveness: handles are never reused for another entity (iMesh leaves that open; meshswap's
// database guarantees it with generations), and while a swap runs only this view changes the
// mesh, so a facet is live unless this view deleted it.
#include <cstdint>
#include <span>
#include <vector>

#include "support/flat_map.hpp"
#include "support/huge_pages.hpp"
#include "views/api_mesh.hpp"
#include "views/mesh_mirror.hpp"

namespace meshswap::views {

class ApiSwapView {
 public:
  ApiSwapView(ApiMesh api, Scope scope);

  /// The in-scope facets, in the database's order.
  swap::LargeVector<Id> facets_in_scope();
  bool in_scope(Id f) const;
  bool is_live(Id f) const { return !dead_.contains(f); }
  std::array<Id, 2> facet_cells(Id f) const { return mirror_.facet_cells(f); }
  std::array<Id, 4> cell_vertices(Id c) const { return mirror_.cell(c).vertices; }  // 2D: the first 3
  std::array<Id, 4> cell_facets(Id c) const { return mirror_.cell(c).facets; }      // 2D: the first 3
  std::array<double, 3> coords(Id v) const { return mirror_.coords(v); }
  /// The vertex's place in the database's list of vertices, which is the input's order.
  std::uint32_t input_order(Id v) const;
  Id facet_model(Id f) const { return mirror_.facet_model(f); }
  int model_dim(Id m) const { return mirror_.model_dim(m); }
  Id cell_region(Id c) const { return mirror_.cell(c).region; }
  /// See Mesh.replaceCavities (idl/mesh.capnp); new_cells holds dim+1 vertices per cell.
  std::vector<Id> replace_cells(std::span<const Id> old_cells, std::span<const Id> new_cells, Id new_boundary);

 private:
  struct Cavity {
    std::vector<Id> kept, inner;  // facets bounding the cavity, facets inside it
  };
  Cavity cavity_of(std::span<const Id> old_cells) const;
  /// What a replacement made: its cells in order and their facets (dim+1 each).
  struct Made {
    std::vector<Id> cells, facets;
  };
  Made replace_in_one_call(std::span<const Id> old_cells, std::span<const Id> new_cells, Id new_boundary);
  Made make_by_plain_calls(std::span<const Id> old_cells, std::span<const Id> new_cells, Id region,
                           const Cavity& cavity);
  /// The plain path's last steps: the new facets classified (created[k] on models[k]) and in
  /// scope, the replaced boundary facets deleted.
  void finish_by_plain_calls(std::span<const Id> created, std::span<const Id> models, std::span<const Id> replaced);
  void join_scope(Id entity, bool is_facet);
  std::vector<Id> iterate(Id set, idl::EntityType type) const;
  /// Lists the vertices, one per call (the single pattern), the first time a place is asked.
  void list_vertices() const;

  ApiMesh api_;
  Scope scope_;
  bool whole_mesh_;
  int dim_;
  idl::EntityType facet_type_;
  bool offers_replace_cavities_;  // the optional call (idl/mesh.capnp), found out once
  mutable MeshMirror mirror_;     // fills itself as it is asked (the single pattern)
  swap::FlatMap<Id, bool> dead_;  // facets this view deleted (all true)
  mutable swap::FlatMap<Id, std::uint32_t> vertex_places_;  // filled whole by list_vertices
};

}  // namespace meshswap::views
