#include "views/api_swap_view.hpp"

#include <algorithm>

namespace meshswap::views {

using idl::EntityTopology;
using idl::EntityType;

namespace {

bool contains(const std::vector<Id>& list, Id x) { return std::find(list.begin(), list.end(), x) != list.end(); }

}  // namespace

ApiSwapView::ApiSwapView(ApiMesh api, Scope scope)
    : api_(api), scope_(scope), dim_(api.mesh.getGeometricDimension()), mirror_(api) {
  if (scope_.set == 0) scope_.set = api_.mesh.getRootSet();
  whole_mesh_ = scope_.set == api_.mesh.getRootSet();
  facet_type_ = type_of_dimension(dim_ - 1);
  cell_topology_ = dim_ == 3 ? EntityTopology::TETRAHEDRON : EntityTopology::TRIANGLE;
}

std::vector<Id> ApiSwapView::facets_in_scope() {
  std::vector<Id> all;
  const Id it = api_.mesh.initEntIter(scope_.set, facet_type_, EntityTopology::ALL_TOPOLOGIES);
  Id next = 0;
  for (bool more = true;;) {
    api_.mesh.getNextEntIter(it, next, more);
    if (!more) break;
    all.push_back(next);
  }
  api_.mesh.endEntIter(it);
  std::vector<Id> out;
  for (Id f : all) {
    if (in_scope(f)) out.push_back(f);
  }
  return out;
}

bool ApiSwapView::in_scope(Id f) const {
  if (!whole_mesh_ && !api_.mesh.isEntContained(scope_.set, f)) return false;
  if (!scope_.tag) return true;
  std::vector<Id> tags;
  api_.mesh.getAllTags(f, tags);
  return contains(tags, *scope_.tag) && api_.mesh.getIntData(f, *scope_.tag) != 0;
}

// ---- replacement: NativeScope::replace_cavity's steps, as IDL calls -----------------------

ApiSwapView::Cavity ApiSwapView::cavity_of(std::span<const Id> old_cells) const {
  // A facet named by two old cells lies inside the cavity; one named once bounds it.
  Cavity cavity;
  const std::size_t per = static_cast<std::size_t>(dim_ + 1);
  for (Id c : old_cells) {
    const auto facets = mirror_.cell(c).facets;
    for (std::size_t i = 0; i < per; ++i) {
      const auto seen = std::find(cavity.kept.begin(), cavity.kept.end(), facets[i]);
      if (seen == cavity.kept.end()) {
        cavity.kept.push_back(facets[i]);
      } else {
        cavity.kept.erase(seen);
        cavity.inner.push_back(facets[i]);
      }
    }
  }
  return cavity;
}

std::vector<Id> ApiSwapView::replace_cells(std::span<const Id> old_cells, std::span<const Id> new_cells,
                                           Id new_boundary) {
  const Id region = cell_region(old_cells[0]);
  const Cavity cavity = cavity_of(old_cells);
  delete_all(old_cells);
  delete_all(cavity.inner);
  mirror_.forget(old_cells, cavity.inner);
  const std::vector<Id> cells = create_cells(new_cells, region);
  mirror_.add_cells(cells, new_cells, region);
  const std::vector<Id> created = new_facets_of(cells, cavity);
  classify_new_facets(created, region, new_boundary);
  join_scope(created, true);
  delete_cellless(cavity.kept);
  return cells;
}

std::vector<Id> ApiSwapView::create_cells(std::span<const Id> new_cells, Id region) {
  const std::size_t per = static_cast<std::size_t>(dim_ + 1);
  const std::size_t n = new_cells.size() / per;
  std::vector<Id> cells(n);
  for (std::size_t i = 0; i < n; ++i) {
    idl::CreationStatus status;
    api_.mesh.createEnt(cell_topology_, new_cells.subspan(i * per, per), cells[i], status);
    api_.relations.setEntClassification(cells[i], region);
    join_scope(std::span(&cells[i], 1), false);
  }
  return cells;
}

// The facets of the new cells that are not the cavity's, in order of first appearance.
std::vector<Id> ApiSwapView::new_facets_of(std::span<const Id> cells, const Cavity& cavity) const {
  std::vector<Id> out;
  const std::size_t per = static_cast<std::size_t>(dim_ + 1);
  for (Id c : cells) {
    const auto facets = cell_facets(c);
    for (std::size_t i = 0; i < per; ++i) {
      if (!contains(cavity.kept, facets[i]) && !contains(out, facets[i])) out.push_back(facets[i]);
    }
  }
  return out;
}

// New facets inside the region take the region; new boundary facets (a boundary
// reconfiguration) take the model face they were made on.
void ApiSwapView::classify_new_facets(std::span<const Id> facets, Id region, Id new_boundary) {
  std::vector<Id> models(facets.size());
  for (std::size_t i = 0; i < facets.size(); ++i) {
    models[i] = mirror_.facet_cells(facets[i])[1] == 0 ? new_boundary : region;
  }
  for (std::size_t i = 0; i < facets.size(); ++i) api_.relations.setEntClassification(facets[i], models[i]);
  mirror_.add_facets(facets, models);
}

// Cavity facets left without a cell (a boundary reconfiguration replaced them) go too.
void ApiSwapView::delete_cellless(std::span<const Id> kept) {
  std::vector<Id> gone;
  for (Id f : kept) {
    if (mirror_.facet_cells(f)[0] == 0) gone.push_back(f);
  }
  delete_all(gone);
  mirror_.forget({}, gone);
}

void ApiSwapView::delete_all(std::span<const Id> entities) {
  for (Id e : entities) api_.mesh.deleteEnt(e);
  dead_.insert(entities.begin(), entities.end());
}

void ApiSwapView::join_scope(std::span<const Id> entities, bool are_facets) {
  if (entities.empty()) return;
  if (!whole_mesh_) {
    for (Id e : entities) api_.mesh.addEntToSet(e, scope_.set);
  }
  if (!are_facets || !scope_.tag) return;
  for (Id e : entities) api_.mesh.setIntData(e, *scope_.tag, 1);
}

}  // namespace meshswap::views
