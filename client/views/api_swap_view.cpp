#include "views/api_swap_view.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "runtime/api_error.hpp"

namespace meshswap::views {

using idl::EntityTopology;
using idl::EntityType;

namespace {

bool contains(const std::vector<Id>& list, Id x) { return std::find(list.begin(), list.end(), x) != list.end(); }

// Whether the database offers Mesh.replaceCavities: an empty call changes nothing, and one
// that does not offer it answers notSupported (idl/mesh.capnp).
bool offers_replace_cavities(idl::glue::MeshApi& mesh) {
  const std::vector<std::int32_t> no_cavities{0};
  std::vector<Id> cells, facets;
  try {
    mesh.replaceCavities(mesh.getRootSet(), 0, {}, {}, no_cavities, {}, no_cavities, {}, cells, facets);
  } catch (const glue::ApiError& e) {
    if (e.code() == static_cast<int>(glue::ErrorCode::not_supported)) return false;
    throw;
  }
  return true;
}

}  // namespace

ApiSwapView::ApiSwapView(ApiMesh api, Scope scope)
    : api_(api), scope_(scope), dim_(api.mesh.getGeometricDimension()), mirror_(api) {
  if (scope_.set == 0) scope_.set = api_.mesh.getRootSet();
  whole_mesh_ = scope_.set == api_.mesh.getRootSet();
  facet_type_ = type_of_dimension(dim_ - 1);
  offers_replace_cavities_ = offers_replace_cavities(api_.mesh);
}

// The set's entities of one type, one per call (the single pattern's iterator).
std::vector<Id> ApiSwapView::iterate(Id set, EntityType type) const {
  std::vector<Id> all;
  const Id it = api_.mesh.initEntIter(set, type, EntityTopology::ALL_TOPOLOGIES);
  Id next = 0;
  for (bool more = true;;) {
    api_.mesh.getNextEntIter(it, next, more);
    if (!more) break;
    all.push_back(next);
  }
  api_.mesh.endEntIter(it);
  return all;
}

swap::LargeVector<Id> ApiSwapView::facets_in_scope() {
  swap::LargeVector<Id> out;
  for (Id f : iterate(scope_.set, facet_type_)) {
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
  for (Id v : iterate(api_.mesh.getRootSet(), EntityType::VERTEX)) {
    vertex_places_.try_emplace(v, static_cast<std::uint32_t>(vertex_places_.size()));
  }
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
  const Made made = offers_replace_cavities_ ? replace_in_one_call(old_cells, new_cells, new_boundary)
                                             : make_by_plain_calls(old_cells, new_cells, region, cavity);
  // What the replacement did: the inner facets went, and so did the kept facets no new cell
  // is on (boundary facets a reconfiguration replaced); the new cells' other facets are new,
  // on the region, or on new_boundary when only one new cell has them.
  std::vector<Id> gone = cavity.inner, replaced;
  for (Id f : cavity.kept) {
    if (!contains(made.facets, f)) replaced.push_back(f);
  }
  gone.insert(gone.end(), replaced.begin(), replaced.end());
  std::vector<Id> created, models;
  for (Id f : made.facets) {
    if (contains(cavity.kept, f) || contains(created, f)) continue;
    created.push_back(f);
    models.push_back(std::count(made.facets.begin(), made.facets.end(), f) == 1 ? new_boundary : region);
  }
  if (!offers_replace_cavities_) finish_by_plain_calls(created, models, replaced);
  mirror_.forget(old_cells, gone);
  for (Id f : gone) dead_.try_emplace(f, true);
  mirror_.add_cells(made.cells, new_cells, made.facets, region);
  mirror_.add_facets(created, models);
  return made.cells;
}

ApiSwapView::Made ApiSwapView::replace_in_one_call(std::span<const Id> old_cells, std::span<const Id> new_cells,
                                                   Id new_boundary) {
  const std::size_t per = static_cast<std::size_t>(dim_ + 1);
  const std::vector<std::uint32_t> handles_only(old_cells.size(), 0);
  const std::vector<std::int32_t> old_offsets{0, static_cast<std::int32_t>(old_cells.size())};
  const std::vector<std::int32_t> new_offsets{0, static_cast<std::int32_t>(new_cells.size() / per)};
  Made made;
  api_.mesh.replaceCavities(scope_.set, scope_.tag.value_or(0), old_cells, handles_only, old_offsets, new_cells,
                            new_offsets, std::vector<Id>{new_boundary}, made.cells, made.facets);
  return made;
}

// ---- replacement by the plain calls (a database without replaceCavities) --------------------
// The paper's order: the old cells go, then the facets inside the cavity (no cell is left on
// them); each new cell is made on its vertices (its missing facets with it) and classified
// on the region; then (finish_by_plain_calls) the new facets are classified, and the cavity's
// boundary facets no new cell is on (a boundary reconfiguration replaced them) go last. Not
// checked whole first, as replaceCavities is: the kernel hands over only cavities it has made
// (new cells strictly positive, filling the old cells' space).
ApiSwapView::Made ApiSwapView::make_by_plain_calls(std::span<const Id> old_cells, std::span<const Id> new_cells,
                                                   Id region, const Cavity& cavity) {
  for (Id c : old_cells) api_.mesh.deleteEnt(c);
  for (Id f : cavity.inner) api_.mesh.deleteEnt(f);
  const std::size_t per = static_cast<std::size_t>(dim_ + 1);
  const EntityTopology topology = dim_ == 2 ? EntityTopology::TRIANGLE : EntityTopology::TETRAHEDRON;
  Made made;
  std::vector<Id> facets;
  for (std::size_t k = 0; k < new_cells.size() / per; ++k) {
    Id cell = 0;
    idl::CreationStatus status{};
    api_.mesh.createEnt(topology, new_cells.subspan(per * k, per), cell, status);
    api_.relations.setEntClassification(cell, region);
    join_scope(cell, false);
    made.cells.push_back(cell);
    api_.mesh.getEntAdj(cell, facet_type_, facets);
    made.facets.insert(made.facets.end(), facets.begin(), facets.end());
  }
  return made;
}

void ApiSwapView::finish_by_plain_calls(std::span<const Id> created, std::span<const Id> models,
                                        std::span<const Id> replaced) {
  for (std::size_t k = 0; k < created.size(); ++k) {
    api_.relations.setEntClassification(created[k], models[k]);
    join_scope(created[k], true);
  }
  for (Id f : replaced) api_.mesh.deleteEnt(f);
}

// New cells and facets join the scope's set (unless it is the whole mesh); with a tag, new
// facets get its value 1 (as replaceCavities does).
void ApiSwapView::join_scope(Id entity, bool is_facet) {
  if (!whole_mesh_) api_.mesh.addEntToSet(entity, scope_.set);
  if (is_facet && scope_.tag) api_.mesh.setIntData(entity, *scope_.tag, 1);
}

}  // namespace meshswap::views
