#pragma once
// MeshMirror: the single pattern's memory (the paper's: one entity per call) of what the
// swap asks of a mesh. Each fact is asked for, one entity per call, the first time it is
// needed, and remembered only if it cannot change while the entity lives (a cell's vertices
// and facets, coordinates, classification, a model entity's dimension); the cells on a facet
// change with every swap around it and are asked for every time. The view that owns it
// tells it what a replacement changed, from the interfaces' own answers.
//
// Invariant (between replacements): every remembered fact equals what the interfaces would
// answer now.
#include <array>
#include <span>
#include <vector>

#include "support/flat_map.hpp"
#include "views/api_mesh.hpp"

namespace meshswap::views {

struct CellRecord {
  std::array<Id, 4> vertices{};  // positively oriented (2D: the first 3)
  std::array<Id, 4> facets{};    // facet i opposite vertex i
  Id region = 0;
};

class MeshMirror {
 public:
  explicit MeshMirror(ApiMesh api);

  CellRecord cell(Id c);
  std::array<Id, 2> facet_cells(Id f);
  Id facet_model(Id f);
  std::array<double, 3> coords(Id v);
  int model_dim(Id m);

  /// What a replacement tells the mirror: cells and facets gone, cells made (their vertices
  /// and facets flat, dim+1 each, on one region), facets made (on these model entities).
  void forget(std::span<const Id> cells, std::span<const Id> facets);
  void add_cells(std::span<const Id> cells, std::span<const Id> vertices, std::span<const Id> facets, Id region);
  void add_facets(std::span<const Id> facets, std::span<const Id> models);

 private:
  ApiMesh api_;
  int dim_;
  idl::EntityType cell_type_, facet_type_;
  swap::FlatMap<Id, CellRecord> cells_;
  swap::FlatMap<Id, Id> facet_models_;
  swap::FlatMap<Id, std::array<double, 3>> coords_;
  swap::FlatMap<Id, int> model_dims_;
  // work arrays, reused across calls
  std::vector<Id> adjacent_;  // work array
};

}  // namespace meshswap::views
