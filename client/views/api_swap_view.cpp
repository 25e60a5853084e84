#include "views/api_swap_view.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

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
}

swap::LargeVector<Id> ApiSwapView::facets_in_scope() {
  std::vector<Id> all;
  const Id it = api_.mesh.initEntIter(scope_.set, facet_type_, EntityTopology::ALL_TOPOLOGIES);
  Id next = 0;
  for (bool more = true;;) {
    api_.mesh.getNextEntIter(it, next, more);
    if (!more) break;
    all.push_back(next);
  }
  api_.mesh.endEntIter(it);
  swap::LargeVector<Id> out;
  for (Id f : all) {
    if (in_scope(f)) out.push_back(f);
  }
  return out;
}

std::uint32_t ApiSwapView::input_order(Id v) const {
  if (vertex_places_.size() == 0) list_vertices();
  const std::uint32_t* place = vertex_places_.find(v);
  if (!place) throw std::invalid_argument("input_order: " + std::to_string(v) + " is not a vertex of the mesh");
  return *place;
}

void ApiSwapView::list_vertices() const {
  const Id it = api_.mesh.initEntIter(api_.mesh.getRootSet(), EntityType::VERTEX, EntityTopology::ALL_TOPOLOGIES);
  Id next = 0;
  for (bool more = true;;) {
    api_.mesh.getNextEntIter(it, next, more);
    if (!more) break;
    vertex_places_.try_emplace(next, static_cast<std::uint32_t>(vertex_places_.size()));
  }
  api_.mesh.endEntIter(it);
}

bool ApiSwapView::in_scope(Id f) const {
  if (!whole_mesh_ && !api_.mesh.isEntContained(scope_.set, f)) return false;
  if (!scope_.tag) return true;
  std::vector<Id> tags;
  api_.mesh.getAllTags(f, tags);
  return contains(tags, *scope_.tag) && api_.mesh.getIntData(f, *scope_.tag) != 0;
}

// ---- replacement: one Mesh.replaceCavities call, whole or not at all -------------------------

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
  const std::size_t per = static_cast<std::size_t>(dim_ + 1);
  const std::vector<std::uint32_t> handles_only(old_cells.size(), 0);
  const std::vector<std::int32_t> old_offsets{0, static_cast<std::int32_t>(old_cells.size())};
  const std::vector<std::int32_t> new_offsets{0, static_cast<std::int32_t>(new_cells.size() / per)};
  std::vector<Id> cells, facets;
  api_.mesh.replaceCavities(scope_.set, scope_.tag.value_or(0), old_cells, handles_only, old_offsets, new_cells,
                            new_offsets, std::vector<Id>{new_boundary}, cells, facets);
  // What the database did, told to the mirror: the inner facets went, and so did the kept
  // facets no new cell is on (boundary facets a reconfiguration replaced); the new cells'
  // other facets are new, on the region, or on new_boundary when only one new cell has them.
  std::vector<Id> gone = cavity.inner;
  for (Id f : cavity.kept) {
    if (!contains(facets, f)) gone.push_back(f);
  }
  mirror_.forget(old_cells, gone);
  for (Id f : gone) dead_.try_emplace(f, true);
  mirror_.add_cells(cells, new_cells, facets, region);
  std::vector<Id> created, models;
  for (Id f : facets) {
    if (contains(cavity.kept, f) || contains(created, f)) continue;
    created.push_back(f);
    models.push_back(std::count(facets.begin(), facets.end(), f) == 1 ? new_boundary : region);
  }
  mirror_.add_facets(created, models);
  return cells;
}

}  // namespace meshswap::views
