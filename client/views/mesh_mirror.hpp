#pragma once
// MeshMirror: a client-side copy of what the swap asks of a mesh — per cell its vertices,
// facets and region, per facet its cells and model entity, per vertex its coordinates, per
// model entity its dimension — filled by block calls and updated by the view that owns it
// after each replacement, from the interfaces' own answers.
//
// Invariant (between replacements): every record equals what the interfaces would answer now.
#include <array>
#include <span>
#include <unordered_map>
#include <vector>

#include "views/api_mesh.hpp"

namespace meshswap::views {

struct CellRecord {
  std::array<Id, 4> vertices{};  // positively oriented (2D: the first 3)
  std::array<Id, 4> facets{};    // facet i opposite vertex i
  Id region = 0;
};

struct FacetRecord {
  std::array<Id, 2> cells{};  // by side; 0 where there is no cell
  Id model = 0;
};

class MeshMirror {
 public:
  /// Copies the whole mesh (the root set) by block calls.
  explicit MeshMirror(ApiMesh api);

  const CellRecord& cell(Id c) const { return cells_.at(c); }
  const FacetRecord& facet(Id f) const { return facets_.at(f); }
  bool has_facet(Id f) const { return facets_.contains(f); }
  const std::array<double, 3>& coords(Id v) const { return coords_.at(v); }
  int model_dim(Id m) const { return model_dims_.at(m); }

  void forget_cells(std::span<const Id> cells);
  void forget_facets(std::span<const Id> facets);
  /// Records cells (their vertices flat, dim+1 each) and asks for their facets.
  void add_cells(std::span<const Id> cells, std::span<const Id> vertices, Id region);
  /// Asks again for the cells and classification of these facets.
  void refresh_facets(std::span<const Id> facets);

 private:
  void load_cells();
  void load_facets();
  void load_vertices();
  void load_model();

  ApiMesh api_;
  int dim_;
  idl::EntityType cell_type_, facet_type_;
  std::unordered_map<Id, CellRecord> cells_;
  std::unordered_map<Id, FacetRecord> facets_;
  std::unordered_map<Id, std::array<double, 3>> coords_;
  std::unordered_map<Id, int> model_dims_;
  // work arrays, reused across calls
  std::vector<Id> ids_, adjacent_, models_;
  std::vector<std::int32_t> offsets_;
};

}  // namespace meshswap::views
