#pragma once
// LocalMesh: the block pattern's client-side copy of a mesh, in dense arrays of local ids,
// filled by block calls and changed only by the view's replacements — which it makes here
// first, exactly as the database will make them (db::NativeScope::replace_cavity): so its
// answers are the database's, in the same order, under other names.
//
//   vertex v: coordinates, server handle
//   cell c:   dim+1 vertices (positively oriented), dim+1 facets (facet i opposite vertex i),
//             region (a local model index); server handle, or its place in the batch not
//             yet sent (CavityBatch)
//   facet f:  cells by side (kNone where none), model entity, live, in scope; server handle
//             once the database has told it
//   model m:  dimension, server handle
//
// Facet ids are never reused: a dead facet stays dead (the kernel may still hold it in a
// queue). Cell ids are: a replacement's new cells take the ids of the cells it (or one before
// it) removed, so that they land where the memory is warm, as the database's slots do. Nothing
// holds a cell id across a replacement but the caller of replace(), which gets the new ones.
#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "views/api_mesh.hpp"
#include "views/handle_index.hpp"

namespace meshswap::views {

struct LocalCell {
  std::array<Local, 4> vertices{kNoLocal, kNoLocal, kNoLocal, kNoLocal};
  std::array<Local, 4> facets{kNoLocal, kNoLocal, kNoLocal, kNoLocal};
  Local region = kNoLocal;
};

/// What one replacement did, as the batch needs it.
struct LocalReplacement {
  std::vector<Local> made;    // the new cells
  bool new_boundary = false;  // some new facet was left on one cell
};

class LocalMesh {
 public:
  /// Loads the whole mesh by block calls; the facets of `scope` are in scope.
  LocalMesh(ApiMesh api, Scope scope);

  int dim() const { return dim_; }
  /// One more than the largest cell id given (the dead included).
  std::size_t cell_count() const { return cells_.size(); }
  Local facet_count() const { return static_cast<Local>(facet_models_.size()); }
  const LocalCell& cell(Local c) const { return cells_[c]; }
  const std::array<Local, 2>& facet_cells(Local f) const { return facet_cells_[f]; }
  Local facet_model(Local f) const { return facet_models_[f]; }
  /// A facet's vertices, sorted (2D: the first two, then kNoLocal).
  const std::array<Local, 3>& facet_vertices(Local f) const { return facet_keys_[f]; }
  bool facet_live(Local f) const { return facet_live_[f] != 0; }
  bool facet_in_scope(Local f) const { return facet_scoped_[f] != 0; }
  const std::array<double, 3>& coords(Local v) const { return coords_[v]; }
  int model_dim(Local m) const { return model_dims_[m]; }

  /// db::NativeScope::replace_cavity on the local copy: old_cells and the facets inside the
  /// cavity go, new_cells (dim+1 local vertices each) come on the old cells' region, new
  /// facets on the region or, when left on one cell, on new_boundary; cavity facets left
  /// with no cell go.
  LocalReplacement replace(std::span<const Local> old_cells, std::span<const Local> new_cells, Local new_boundary);

  // ---- the server's names ------------------------------------------------------------------
  Id vertex_handle(Local v) const { return vertex_handles_[v]; }
  Id model_handle(Local m) const { return model_handles_.at(m); }
  Id cell_handle(Local c) const { return cell_handles_[c]; }
  void set_cell_handle(Local c, Id h) { cell_handles_[c] = h; }
  /// Records the server's handle of a live facet (dead ones are not remembered).
  void name_facet(Local f, Id h) {
    if (facet_live(f)) facet_handles_[f] = h;
  }
  /// The live local facet of each server handle (kNoLocal for one unknown), in their order.
  std::vector<Local> facets_of(std::span<const Id> handles);

 private:
  void load_vertices();
  void load_model();
  void load_facets();
  /// Which facets are in scope (load_facets first).
  void load_scope(Scope scope, const HandleIndex& facet_of_handle);
  void load_cells(const HandleIndex& facet_of_handle);
  Local local_model(Id m) const;
  Local add_facet(Local model);
  /// A removed cell's id, or a new one.
  Local new_cell_id();
  void kill_facet(Local f);
  /// The facet with these vertices among nearby_, or kNoLocal.
  Local find_nearby(const std::array<Local, 3>& key) const;
  std::array<Local, 3> facet_key(const std::array<Local, 4>& cell, int i) const;

  ApiMesh api_;
  int dim_;
  std::vector<std::array<double, 3>> coords_;
  std::vector<Id> vertex_handles_;
  std::vector<LocalCell> cells_;
  std::vector<Id> cell_handles_;
  std::vector<std::array<Local, 2>> facet_cells_;
  std::vector<Local> facet_models_;
  std::vector<std::uint8_t> facet_live_, facet_scoped_;
  std::vector<std::array<Local, 3>> facet_keys_;  // sorted vertices
  std::vector<Id> facet_handles_;                 // 0: not known (yet)
  std::vector<int> model_dims_;
  std::vector<Id> model_handles_;
  HandleIndex model_of_handle_;
  // work arrays
  HandleIndex live_facet_of_handle_;  // facets_of's, its memory kept from one pass to the next
  std::vector<Local> kept_, inner_, created_;
  std::vector<Local> free_cells_;  // ids of removed cells, the next new cells' (last first)
  std::vector<std::pair<std::array<Local, 3>, Local>> nearby_;  // a replacement's facets: key, facet
};

}  // namespace meshswap::views
