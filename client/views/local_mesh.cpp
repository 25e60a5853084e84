#include "views/local_mesh.hpp"

#include "support/cavity_faces.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace meshswap::views {

using idl::EntityTopology;
using idl::EntityType;

namespace {

std::array<Local, 3> sorted_key(std::array<Local, 3> k, int count) {
  if (count == 2) k[2] = kNoLocal;
  // A three-comparator sorting network (kNoLocal is the largest value, so 2D keys sort too).
  if (k[0] > k[1]) std::swap(k[0], k[1]);
  if (k[1] > k[2]) std::swap(k[1], k[2]);
  if (k[0] > k[1]) std::swap(k[0], k[1]);
  return k;
}

[[noreturn]] void inconsistent(const std::string& what) {
  throw std::runtime_error("the mesh's answers do not fit together: " + what);
}

[[noreturn, gnu::noinline]] void not_the_meshs(const char* what, Id h) {
  inconsistent(std::string(what) + " " + std::to_string(h) + " is not one of the mesh's");
}

// Inline, its failure apart: the copy looks up every corner of every cell.
Local local_of(const HandleIndex& index, Id h, const char* what) {
  const Local l = index.find(h);
  if (l == kNoLocal) [[unlikely]] not_the_meshs(what, h);
  return l;
}

}  // namespace

LocalMesh::LocalMesh(ApiMesh api, Scope scope) : api_(api), dim_(api.mesh.getGeometricDimension()) {
  load_vertices();
  load_model();
  load_facets();
  const HandleIndex facet_of_handle(facet_handles_);  // for the scope and the cells' facets
  load_scope(scope, facet_of_handle);
  load_cells(facet_of_handle);
}

// ---- the first copy, by block calls ---------------------------------------------------------

void LocalMesh::load_vertices() {
  std::vector<double> xyz;
  api_.mesh.getEntities(api_.mesh.getRootSet(), EntityType::VERTEX, EntityTopology::ALL_TOPOLOGIES, vertex_handles_);
  api_.mesh.getVtxArrCoords(vertex_handles_, idl::StorageOrder::INTERLEAVED, xyz);
  if (xyz.size() != 3 * vertex_handles_.size()) inconsistent("getVtxArrCoords gave the wrong number of coordinates");
  coords_.resize(vertex_handles_.size());
  for (std::size_t i = 0; i < coords_.size(); ++i) coords_[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
}

void LocalMesh::load_model() {
  std::vector<Id> entities;
  std::vector<std::int32_t> dims;
  for (int d = 0; d <= 3; ++d) {
    api_.model.getEntities(d, entities);
    api_.model.getEntArrType(entities, dims);
    model_handles_.insert(model_handles_.end(), entities.begin(), entities.end());
    model_dims_.insert(model_dims_.end(), dims.begin(), dims.end());
  }
  model_of_handle_ = HandleIndex(model_handles_);
}

Local LocalMesh::local_model(Id m) const { return local_of(model_of_handle_, m, "model entity"); }

void LocalMesh::load_facets() {
  std::vector<Id> models;
  api_.mesh.getEntities(api_.mesh.getRootSet(), type_of_dimension(dim_ - 1), EntityTopology::ALL_TOPOLOGIES,
                        facet_handles_);
  api_.relations.getEntArrClassification(facet_handles_, models);
  const std::size_t n = facet_handles_.size();
  facet_models_.resize(n);
  for (std::size_t i = 0; i < n; ++i) facet_models_[i] = local_model(models[i]);
  facet_cells_.assign(n, {kNoLocal, kNoLocal});
  facet_keys_.resize(n);
  facet_live_.assign(n, 1);
}

void LocalMesh::load_scope(Scope scope, const HandleIndex& facet_of_handle) {
  const Id root = api_.mesh.getRootSet();
  const bool whole_mesh = scope.set == 0 || scope.set == root;
  facet_scoped_.assign(facet_handles_.size(), whole_mesh && !scope.tag ? 1 : 0);
  if (whole_mesh && !scope.tag) return;
  std::vector<Id> members, tags;
  if (!whole_mesh) {
    api_.mesh.getEntities(scope.set, type_of_dimension(dim_ - 1), EntityTopology::ALL_TOPOLOGIES, members);
  }
  for (Id h : whole_mesh ? std::span<const Id>(facet_handles_) : std::span<const Id>(members)) {
    bool in = true;
    if (scope.tag) {
      api_.mesh.getAllTags(h, tags);
      in = std::find(tags.begin(), tags.end(), *scope.tag) != tags.end() && api_.mesh.getIntData(h, *scope.tag) != 0;
    }
    facet_scoped_[local_of(facet_of_handle, h, "facet")] = in ? 1 : 0;
  }
}

void LocalMesh::load_cells(const HandleIndex& facet_of_handle) {
  std::vector<Id> adjacent, models;
  std::vector<std::int32_t> offsets;
  const auto per = static_cast<std::size_t>(dim_ + 1);
  const auto check_shape = [&](std::size_t n, const char* what) {
    if (offsets.size() != n + 1 || adjacent.size() != per * n) inconsistent(std::string("getEntArrAdj of ") + what);
    for (std::size_t i = 0; i < n; ++i) {
      if (static_cast<std::size_t>(offsets[i]) != per * i) inconsistent(std::string("getEntArrAdj of ") + what);
    }
  };
  api_.mesh.getEntities(api_.mesh.getRootSet(), type_of_dimension(dim_), EntityTopology::ALL_TOPOLOGIES, cell_handles_);
  const std::size_t n = cell_handles_.size();
  cells_.resize(n);
  const HandleIndex vertex_of(vertex_handles_);
  api_.mesh.getEntArrAdj(cell_handles_, EntityType::VERTEX, adjacent, offsets);
  check_shape(n, "cells' vertices");
  for (std::size_t c = 0; c < n; ++c) {
    for (std::size_t i = 0; i < per; ++i) cells_[c].vertices[i] = local_of(vertex_of, adjacent[per * c + i], "vertex");
  }
  api_.mesh.getEntArrAdj(cell_handles_, type_of_dimension(dim_ - 1), adjacent, offsets);
  check_shape(n, "cells' facets");
  api_.relations.getEntArrClassification(cell_handles_, models);
  for (std::size_t c = 0; c < n; ++c) {
    for (std::size_t i = 0; i < per; ++i) {
      const Local f = local_of(facet_of_handle, adjacent[per * c + i], "facet");
      cells_[c].facets[i] = f;
      facet_keys_[f] = facet_key(cells_[c].vertices, static_cast<int>(i));
    }
    cells_[c].region = local_model(models[c]);
  }
  // Each facet's cells by side, in the database's order.
  const HandleIndex cell_of(cell_handles_);
  api_.mesh.getEntArrAdj(facet_handles_, type_of_dimension(dim_), adjacent, offsets);
  for (std::size_t f = 0; f < facet_handles_.size(); ++f) {
    const auto begin = static_cast<std::size_t>(offsets[f]), end = static_cast<std::size_t>(offsets[f + 1]);
    if (end - begin > 2) inconsistent("facet " + std::to_string(facet_handles_[f]) + " has more than two cells");
    for (std::size_t k = begin; k < end; ++k) facet_cells_[f][k - begin] = local_of(cell_of, adjacent[k], "cell");
  }
}

// ---- the server's names -----------------------------------------------------------------------

std::vector<Local> LocalMesh::facets_of(std::span<const Id> handles) {
  // Sized by the live facets: the dead ones (never reused) outnumber them many times over.
  HandleIndex& by_handle = live_facet_of_handle_;
  by_handle.reserve(static_cast<std::size_t>(std::count(facet_live_.begin(), facet_live_.end(), 1)));
  for (Local f = 0; f < facet_count(); ++f) {
    if (facet_live(f)) by_handle.insert(facet_handles_[f], f);
  }
  std::vector<Local> out;
  out.reserve(handles.size());
  for (Id h : handles) out.push_back(by_handle.find(h));
  return out;
}

// ---- replacement: db::NativeScope::replace_cavity, step for step ------------------------------

std::array<Local, 3> LocalMesh::facet_key(const std::array<Local, 4>& cell, int i) const {
  std::array<Local, 3> k{kNoLocal, kNoLocal, kNoLocal};
  int n = 0;
  for (int j = 0; j <= dim_; ++j) {
    if (j != i) k[static_cast<std::size_t>(n++)] = cell[static_cast<std::size_t>(j)];
  }
  return sorted_key(k, dim_);
}

// One branch per candidate: most comparisons fail, and three short-circuit tests mispredict.
Local LocalMesh::find_nearby(const std::array<Local, 3>& key) const {
  for (const auto& [k, f] : nearby_) {
    if (((k[0] ^ key[0]) | (k[1] ^ key[1]) | (k[2] ^ key[2])) == 0) return f;
  }
  return kNoLocal;
}

Local LocalMesh::add_facet(Local model) {
  const auto f = static_cast<Local>(facet_models_.size());
  facet_cells_.push_back({kNoLocal, kNoLocal});
  facet_models_.push_back(model);
  facet_live_.push_back(1);
  facet_scoped_.push_back(1);  // new facets join the scope
  facet_keys_.push_back({});
  facet_handles_.push_back(0);
  return f;
}

Local LocalMesh::new_cell_id() {
  if (free_cells_.empty()) {
    cells_.emplace_back();
    cell_handles_.push_back(0);
    return static_cast<Local>(cells_.size() - 1);
  }
  const Local c = free_cells_.back();
  free_cells_.pop_back();
  cell_handles_[c] = 0;
  return c;
}

void LocalMesh::kill_facet(Local f) {
  facet_live_[f] = 0;
  facet_handles_[f] = 0;
}

LocalReplacement LocalMesh::replace(std::span<const Local> old_cells, std::span<const Local> new_cells,
                                    Local new_boundary) {
  // Inner facets go, kept ones bound the cavity (told apart before any cell leaves its facets).
  const Local region = cells_[old_cells[0]].region;
  const auto per = static_cast<std::size_t>(dim_ + 1);
  auto facets_of = [&](Local c) { return std::span(cells_[c].facets).first(per); };
  swap::split_cavity_faces<Local, Local>(old_cells, facets_of, [&](Local f) -> auto& { return facet_cells_[f]; },
                                         kept_, inner_);
  for (Local c : old_cells) {
    for (Local f : facets_of(c)) swap::leave_face(facet_cells_[f], c, kNoLocal);  // the database's delete_cell_slot
  }
  free_cells_.insert(free_cells_.end(), old_cells.rbegin(), old_cells.rend());
  for (Local f : inner_) kill_facet(f);
  LocalReplacement out;
  created_.clear();
  // The new cells' facets are the kept ones and those they make themselves (the cavity
  // touches no facet outside it): each is found among those, keys kept side by side.
  nearby_.clear();
  for (Local f : kept_) nearby_.emplace_back(facet_keys_[f], f);
  for (std::size_t k = 0; k < new_cells.size() / per; ++k) {
    const Local c = new_cell_id();
    LocalCell cell;
    std::copy_n(new_cells.begin() + static_cast<std::ptrdiff_t>(k * per), per, cell.vertices.begin());
    cell.region = region;
    for (std::size_t i = 0; i < per; ++i) {
      const auto key = facet_key(cell.vertices, static_cast<int>(i));
      Local f = find_nearby(key);
      if (f == kNoLocal) {
        f = add_facet(region);
        facet_keys_[f] = key;
        created_.push_back(f);
        nearby_.emplace_back(key, f);
      }
      auto& side = facet_cells_[f];
      (side[0] == kNoLocal ? side[0] : side[1]) = c;
      cell.facets[i] = f;
    }
    cells_[c] = cell;
    out.made.push_back(c);
  }
  for (Local f : created_) {
    if (facet_cells_[f][1] != kNoLocal) continue;
    facet_models_[f] = new_boundary;
    out.new_boundary = true;
  }
  // Cavity facets left without a cell (a boundary reconfiguration replaced them) go too.
  for (Local f : kept_) {
    if (facet_cells_[f][0] == kNoLocal) kill_facet(f);
  }
  return out;
}

}  // namespace meshswap::views
