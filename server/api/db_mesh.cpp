// DbMesh: the read side — the instance, counts, entities, iterators, adjacency, coordinates.
#include "api/db_mesh.hpp"

#include <string>

#include "api/idl_types.hpp"
#include "db/error.hpp"

namespace meshswap::api {

using db::DbError;
using db::ErrorCode;
using db::Handle;

std::uint64_t DbMesh::getRootSet() { return db().sets().root().value; }

std::int32_t DbMesh::getGeometricDimension() { return db().dim(); }

db::Handle DbMesh::live_set(std::uint64_t set, const char* call) {
  const Handle h{set};
  if (h.kind() != db::EntityType::set || !db().sets().live(h)) {
    throw DbError(ErrorCode::invalid_entityset_handle, call, "not a live entity set of this mesh");
  }
  return h;
}

db::Handle DbMesh::live_entity(std::uint64_t entity, const char* call) {
  const Handle h{entity};
  db().check(h, call);
  return h;
}

db::Handle DbMesh::tag_owner(std::uint64_t owner, const char* call) {
  const Handle h{owner};
  return h.kind() == db::EntityType::set ? live_set(owner, call) : live_entity(owner, call);
}

std::vector<db::Handle> DbMesh::entities_of(db::Handle set, EntityType type, EntityTopology topo, const char* call) {
  const auto db_type = to_db(type, call);
  const auto db_topo = to_db(topo, call);
  std::vector<Handle> out;
  for (int d = 0; d <= 3; ++d) {
    const auto t = db::type_of_dimension(d);
    if (db_type && *db_type != t) continue;
    db::EntityIterator it = db().begin_iteration(set, t, db_topo);
    db().drain(it, out);
  }
  return out;
}

std::int32_t DbMesh::getNumOfType(std::uint64_t set, EntityType type) {
  const char* call = "getNumOfType";
  const Handle s = live_set(set, call);
  if (db().sets().is_root(s) && type != EntityType::ALL_TYPES) {
    const auto t = *to_db(type, call);
    const bool stored = t == db::EntityType::vertex || t == db().facet_type() || t == db().cell_type();
    return stored ? static_cast<std::int32_t>(db().count(t)) : 0;
  }
  return static_cast<std::int32_t>(entities_of(s, type, EntityTopology::ALL_TOPOLOGIES, call).size());
}

std::int32_t DbMesh::getNumOfTopo(std::uint64_t set, EntityTopology topo) {
  const char* call = "getNumOfTopo";
  return static_cast<std::int32_t>(entities_of(live_set(set, call), EntityType::ALL_TYPES, topo, call).size());
}

void DbMesh::getEntities(std::uint64_t set, EntityType type, EntityTopology topo, std::vector<std::uint64_t>& entities) {
  const char* call = "getEntities";
  const auto found = entities_of(live_set(set, call), type, topo, call);
  entities.resize(found.size());
  for (std::size_t i = 0; i < found.size(); ++i) entities[i] = found[i].value;
}

EntityType DbMesh::getEntType(std::uint64_t entity) { return to_idl(live_entity(entity, "getEntType").kind()); }

EntityTopology DbMesh::getEntTopo(std::uint64_t entity) {
  return to_idl(db().topology(live_entity(entity, "getEntTopo")));
}

void DbMesh::getEntArrType(std::span<const std::uint64_t> entities, std::vector<EntityType>& types) {
  types.resize(entities.size());
  for (std::size_t i = 0; i < entities.size(); ++i) types[i] = to_idl(live_entity(entities[i], "getEntArrType").kind());
}

// ---- iterators ----------------------------------------------------------------------------

std::uint64_t DbMesh::initEntIter(std::uint64_t set, EntityType type, EntityTopology topo) {
  const char* call = "initEntIter";
  const Handle s = live_set(set, call);
  const auto db_type = to_db(type, call);
  if (!db_type) throw DbError(ErrorCode::not_supported, call, "an iterator is over one entity type");
  const std::uint64_t handle = instance_->next_iterator++;
  instance_->iterators().emplace(handle, db().begin_iteration(s, *db_type, to_db(topo, call)));
  return handle;
}

db::EntityIterator& DbMesh::iterator(std::uint64_t handle, const char* call) {
  auto& iterators = instance_->iterators();
  const auto found = iterators.find(handle);
  if (found == iterators.end()) {
    throw DbError(ErrorCode::invalid_iterator_handle, call, "no such iterator (never made, or ended)");
  }
  return found->second;
}

void DbMesh::getNextEntIter(std::uint64_t it, std::uint64_t& entity, bool& hasData) {
  Handle next;
  hasData = db().next(iterator(it, "getNextEntIter"), next);
  entity = hasData ? next.value : 0;
}

void DbMesh::resetEntIter(std::uint64_t it) {
  db::EntityIterator& i = iterator(it, "resetEntIter");
  i.cursor = 0;
}

void DbMesh::endEntIter(std::uint64_t it) {
  iterator(it, "endEntIter");
  instance_->iterators().erase(it);
}

// ---- adjacency and coordinates ------------------------------------------------------------

void DbMesh::getEntAdj(std::uint64_t entity, EntityType typeRequested, std::vector<std::uint64_t>& adjacent) {
  const char* call = "getEntAdj";
  const auto type = to_db(typeRequested, call);
  if (!type) throw DbError(ErrorCode::not_supported, call, "adjacency to all types is not supported");
  adjacent.clear();
  db().append_adjacent_values(Handle{entity}, *type, adjacent);
}

void DbMesh::getEntArrAdj(std::span<const std::uint64_t> entities, EntityType typeRequested,
                          std::vector<std::uint64_t>& adjacent, std::vector<std::int32_t>& offsets) {
  const char* call = "getEntArrAdj";
  const auto type = to_db(typeRequested, call);
  if (!type) throw DbError(ErrorCode::not_supported, call, "adjacency to all types is not supported");
  adjacent.clear();
  adjacent.reserve(entities.size() * static_cast<std::size_t>(db().cell_size()));  // a cell's vertices or facets
  offsets.resize(entities.size() + 1);
  offsets[0] = 0;
  for (std::size_t i = 0; i < entities.size(); ++i) {
    db().append_adjacent_values(Handle{entities[i]}, *type, adjacent);
    offsets[i + 1] = static_cast<std::int32_t>(adjacent.size());
  }
}

void DbMesh::getVtxCoord(std::uint64_t vertex, double& x, double& y, double& z) {
  const auto p = db().coords(Handle{vertex});  // checks liveness and type
  x = p[0], y = p[1], z = p[2];
}

void DbMesh::getVtxArrCoords(std::span<const std::uint64_t> vertices, StorageOrder order, std::vector<double>& coords) {
  const std::size_t n = vertices.size();
  coords.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Handle v = live_entity(vertices[i], "getVtxArrCoords");
    if (v.kind() != db::EntityType::vertex) {
      throw DbError(ErrorCode::invalid_entity_type, "getVtxArrCoords", "entity " + std::to_string(i) + " is not a vertex");
    }
    const double* p = db().vertex_xyz(v.index());  // checked above
    for (std::size_t k = 0; k < 3; ++k) coords[order == StorageOrder::INTERLEAVED ? 3 * i + k : k * n + i] = p[k];
  }
}

}  // namespace meshswap::api
