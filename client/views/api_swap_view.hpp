#pragma once
// ApiSwapView: the swap's view of a mesh seen only through the IDL's interfaces (ApiMesh),
// for either dimension; ApiView2D and ApiView3D (api_views.hpp) give it the names of the
// swap kernels' concepts. Its answers, and the calls a replacement makes to the database,
// follow NativeScope (server/db/native_scope.hpp) step for step, so every linkage leaves the
// same mesh behind.
//
// Liveness: handles are never reused for another entity (iMesh leaves that open; meshswap's
// database guarantees it with generations), and while a swap runs only this view changes the
// mesh, so a facet is live unless this view deleted it.
#include <memory>
#include <optional>
#include <span>
#include <unordered_set>
#include <vector>

#include "views/api_mesh.hpp"
#include "views/mesh_mirror.hpp"

namespace meshswap::views {

class ApiSwapView {
 public:
  ApiSwapView(ApiMesh api, CallPattern pattern, Scope scope);

  int dim() const { return dim_; }
  /// The in-scope facets, in the database's order.
  std::vector<Id> facets_in_scope();
  bool in_scope(Id f) const;
  bool is_live(Id f) const { return mirror_ ? mirror_->has_facet(f) : !dead_.contains(f); }
  std::array<Id, 2> facet_cells(Id f) const;
  std::array<Id, 4> cell_vertices(Id c) const;  // 2D: the first 3
  std::array<Id, 4> cell_facets(Id c) const;    // 2D: the first 3
  std::array<double, 3> coords(Id v) const;
  Id facet_model(Id f) const;
  int model_dim(Id m) const;
  Id cell_region(Id c) const;
  /// See NativeScope::replace_cavity; new_cells holds dim+1 vertices per cell.
  std::vector<Id> replace_cells(std::span<const Id> old_cells, std::span<const Id> new_cells, Id new_boundary);

 private:
  struct Cavity {
    std::vector<Id> kept, inner;  // facets bounding the cavity, facets inside it
  };
  Cavity cavity_of(std::span<const Id> old_cells) const;
  std::vector<Id> create_cells(std::span<const Id> new_cells, Id region);
  std::vector<Id> new_facets_of(std::span<const Id> cells, const Cavity& cavity) const;
  void classify_new_facets(std::span<const Id> facets, Id region, Id new_boundary);
  void delete_cellless(std::span<const Id> kept);
  void delete_all(std::span<const Id> entities);
  void join_scope(std::span<const Id> entities, bool are_facets);
  std::vector<Id> adjacent(Id entity, idl::EntityType type) const;

  ApiMesh api_;
  CallPattern pattern_;
  Scope scope_;
  bool whole_mesh_;
  int dim_;
  idl::EntityType cell_type_, facet_type_;
  idl::EntityTopology cell_topology_;
  std::unique_ptr<MeshMirror> mirror_;  // the block pattern's
  std::unordered_set<Id> dead_;         // the single pattern's: facets this view deleted
  mutable std::vector<Id> work_;
};

}  // namespace meshswap::views
