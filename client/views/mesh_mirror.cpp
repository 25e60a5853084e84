#include "views/mesh_mirror.hpp"

#include <stdexcept>

namespace meshswap::views {

using idl::EntityTopology;
using idl::EntityType;

namespace {

EntityType type_of_dimension(int d) {
  constexpr EntityType by_dim[] = {EntityType::VERTEX, EntityType::EDGE, EntityType::FACE, EntityType::REGION};
  return by_dim[d];
}

}  // namespace

MeshMirror::MeshMirror(ApiMesh api)
    : api_(api),
      dim_(api.mesh.getGeometricDimension()),
      cell_type_(type_of_dimension(dim_)),
      facet_type_(type_of_dimension(dim_ - 1)) {
  load_cells();
  load_facets();
  load_vertices();
  load_model();
}

void MeshMirror::load_cells() {
  std::vector<Id> cells;
  api_.mesh.getEntities(api_.mesh.getRootSet(), cell_type_, EntityTopology::ALL_TOPOLOGIES, cells);
  api_.mesh.getEntArrAdj(cells, EntityType::VERTEX, adjacent_, offsets_);
  cells_.reserve(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    CellRecord& r = cells_[cells[i]];
    for (int k = offsets_[i]; k < offsets_[i + 1]; ++k) r.vertices[static_cast<std::size_t>(k - offsets_[i])] = adjacent_[static_cast<std::size_t>(k)];
  }
  api_.mesh.getEntArrAdj(cells, facet_type_, adjacent_, offsets_);
  api_.relations.getEntArrClassification(cells, models_);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    CellRecord& r = cells_[cells[i]];
    for (int k = offsets_[i]; k < offsets_[i + 1]; ++k) r.facets[static_cast<std::size_t>(k - offsets_[i])] = adjacent_[static_cast<std::size_t>(k)];
    r.region = models_[i];
  }
}

void MeshMirror::load_facets() {
  std::vector<Id> facets;
  api_.mesh.getEntities(api_.mesh.getRootSet(), facet_type_, EntityTopology::ALL_TOPOLOGIES, facets);
  facets_.reserve(facets.size());
  refresh_facets(facets);
}

void MeshMirror::load_vertices() {
  std::vector<Id> vertices;
  std::vector<double> xyz;
  api_.mesh.getEntities(api_.mesh.getRootSet(), EntityType::VERTEX, EntityTopology::ALL_TOPOLOGIES, vertices);
  api_.mesh.getVtxArrCoords(vertices, idl::StorageOrder::INTERLEAVED, xyz);
  coords_.reserve(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) coords_[vertices[i]] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
}

void MeshMirror::load_model() {
  std::vector<Id> entities;
  std::vector<std::int32_t> dims;
  for (int d = 0; d <= 3; ++d) {
    api_.model.getEntities(d, entities);
    api_.model.getEntArrType(entities, dims);
    for (std::size_t i = 0; i < entities.size(); ++i) model_dims_[entities[i]] = dims[i];
  }
}

void MeshMirror::forget_cells(std::span<const Id> cells) {
  for (Id c : cells) cells_.erase(c);
}

void MeshMirror::forget_facets(std::span<const Id> facets) {
  for (Id f : facets) facets_.erase(f);
}

void MeshMirror::add_cells(std::span<const Id> cells, std::span<const Id> vertices, Id region) {
  const std::size_t per = static_cast<std::size_t>(dim_ + 1);
  api_.mesh.getEntArrAdj(cells, facet_type_, adjacent_, offsets_);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    CellRecord& r = cells_[cells[i]];
    for (std::size_t k = 0; k < per; ++k) {
      r.vertices[k] = vertices[i * per + k];
      r.facets[k] = adjacent_[static_cast<std::size_t>(offsets_[i]) + k];
    }
    r.region = region;
  }
}

void MeshMirror::refresh_facets(std::span<const Id> facets) {
  api_.mesh.getEntArrAdj(facets, cell_type_, adjacent_, offsets_);
  api_.relations.getEntArrClassification(facets, models_);
  for (std::size_t i = 0; i < facets.size(); ++i) {
    FacetRecord& r = facets_[facets[i]];
    r.cells = {0, 0};
    const int n = offsets_[i + 1] - offsets_[i];
    if (n > 2) throw std::runtime_error("Mesh.getEntArrAdj: a facet with more than two cells");
    for (int k = 0; k < n; ++k) r.cells[static_cast<std::size_t>(k)] = adjacent_[static_cast<std::size_t>(offsets_[i] + k)];
    r.model = models_[i];
  }
}

}  // namespace meshswap::views
