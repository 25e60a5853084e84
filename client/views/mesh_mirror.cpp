#include "views/mesh_mirror.hpp"

#include <algorithm>
#include <stdexcept>

namespace meshswap::views {

using idl::EntityTopology;
using idl::EntityType;

namespace {

std::array<Id, 2> two_sides(std::span<const Id> cells, Id facet) {
  if (cells.size() > 2) {
    throw std::runtime_error("Mesh.getEntAdj: facet " + std::to_string(facet) + " has more than two cells");
  }
  return {cells.empty() ? 0 : cells[0], cells.size() < 2 ? 0 : cells[1]};
}

}  // namespace

MeshMirror::MeshMirror(ApiMesh api)
    : api_(api),
      dim_(api.mesh.getGeometricDimension()),
      cell_type_(type_of_dimension(dim_)),
      facet_type_(type_of_dimension(dim_ - 1)) {}

// ---- the facts, remembered or asked for -----------------------------------------------------

CellRecord MeshMirror::cell(Id c) {
  if (const CellRecord* known = cells_.find(c)) return *known;
  CellRecord r;
  api_.mesh.getEntAdj(c, EntityType::VERTEX, adjacent_);
  std::copy(adjacent_.begin(), adjacent_.end(), r.vertices.begin());
  api_.mesh.getEntAdj(c, facet_type_, adjacent_);
  std::copy(adjacent_.begin(), adjacent_.end(), r.facets.begin());
  r.region = api_.relations.getEntClassification(c);
  cells_.try_emplace(c, r);
  return r;
}

std::array<Id, 2> MeshMirror::facet_cells(Id f) {
  api_.mesh.getEntAdj(f, cell_type_, adjacent_);
  return two_sides(adjacent_, f);
}

Id MeshMirror::facet_model(Id f) {
  if (const Id* known = facet_models_.find(f)) return *known;
  return *facet_models_.try_emplace(f, api_.relations.getEntClassification(f)).first;
}

std::array<double, 3> MeshMirror::coords(Id v) {
  if (const auto* known = coords_.find(v)) return *known;
  std::array<double, 3> p;
  api_.mesh.getVtxCoord(v, p[0], p[1], p[2]);
  coords_.try_emplace(v, p);
  return p;
}

int MeshMirror::model_dim(Id m) {
  if (const int* known = model_dims_.find(m)) return *known;
  return *model_dims_.try_emplace(m, api_.model.getEntType(m)).first;
}

// ---- after a replacement ------------------------------------------------------------------

void MeshMirror::forget(std::span<const Id> cells, std::span<const Id> facets) {
  for (Id c : cells) cells_.erase(c);
  for (Id f : facets) facet_models_.erase(f);
}

void MeshMirror::add_cells(std::span<const Id> cells, std::span<const Id> vertices, std::span<const Id> facets,
                           Id region) {
  const std::size_t per = static_cast<std::size_t>(dim_ + 1);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    CellRecord& r = cells_[cells[i]];
    std::copy_n(vertices.begin() + static_cast<std::ptrdiff_t>(i * per), per, r.vertices.begin());
    std::copy_n(facets.begin() + static_cast<std::ptrdiff_t>(i * per), per, r.facets.begin());
    r.region = region;
  }
}

void MeshMirror::add_facets(std::span<const Id> facets, std::span<const Id> models) {
  for (std::size_t i = 0; i < facets.size(); ++i) facet_models_[facets[i]] = models[i];
}

}  // namespace meshswap::views
