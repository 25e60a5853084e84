// DbMesh: the write side — creation and deletion of entities, entity sets.
#include <cmath>
#include <string>

#include "api/db_mesh.hpp"
#include "api/idl_types.hpp"
#include "db/error.hpp"

namespace meshswap::api {

using db::DbError;
using db::ErrorCode;
using db::Handle;

namespace {

std::vector<Handle> handles(std::span<const std::uint64_t> values) {
  std::vector<Handle> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = Handle{values[i]};
  return out;
}

}  // namespace

std::uint64_t DbMesh::createVtx(double x, double y, double z) {
  return db().create_vertex({x, y, z}, db::kUnclassified).value;
}

void DbMesh::createVtxArr(StorageOrder order, std::span<const double> coords, std::vector<std::uint64_t>& vertices) {
  if (coords.size() % 3 != 0) {
    throw DbError(ErrorCode::bad_array_size, "createVtxArr", "coordinates are not a multiple of 3");
  }
  const std::size_t n = coords.size() / 3;
  for (double c : coords) {
    if (!std::isfinite(c)) throw DbError(ErrorCode::invalid_argument, "createVtxArr", "a coordinate is not finite");
  }
  vertices.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto at = [&](std::size_t k) { return coords[order == StorageOrder::INTERLEAVED ? 3 * i + k : k * n + i]; };
    vertices[i] = db().create_vertex({at(0), at(1), at(2)}, db::kUnclassified).value;
  }
}

void DbMesh::createEnt(EntityTopology topo, std::span<const std::uint64_t> lowerOrderEntities, std::uint64_t& entity,
                       CreationStatus& status) {
  const char* call = "createEnt";
  const auto t = to_db(topo, call);
  const auto vertices = handles(lowerOrderEntities);
  std::pair<Handle, db::CreationStatus> made;
  if (t && *t == db::simplex_topology(db().dim())) {
    made = db().create_cell(vertices, db::kUnclassified);
  } else if (t && *t == db::simplex_topology(db().dim() - 1)) {
    made = db().create_facet(vertices, db::kUnclassified);
  } else {
    throw DbError(ErrorCode::invalid_entity_topology, call,
                  "a " + std::to_string(db().dim()) + "D mesh creates only its cells and facets");
  }
  entity = made.first.value;
  status = to_idl(made.second);
}

void DbMesh::createEntArr(EntityTopology topo, std::span<const std::uint64_t> lowerOrderEntities,
                          std::vector<std::uint64_t>& entities, std::vector<CreationStatus>& statuses) {
  const auto t = to_db(topo, "createEntArr");
  const std::size_t per = t == db::Topology::tetrahedron ? 4 : t == db::Topology::triangle ? 3 : 2;
  if (lowerOrderEntities.size() % per != 0) {
    throw DbError(ErrorCode::bad_array_size, "createEntArr", "vertices are not a multiple of " + std::to_string(per));
  }
  const std::size_t n = lowerOrderEntities.size() / per;
  entities.resize(n);
  statuses.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    try {
      createEnt(topo, lowerOrderEntities.subspan(i * per, per), entities[i], statuses[i]);
    } catch (...) {
      // Whole or not at all: what this call made goes again, newest first.
      for (std::size_t k = i; k-- > 0;) {
        if (statuses[k] == CreationStatus::NEW) db().delete_entity(Handle{entities[k]});
      }
      throw;
    }
  }
}

void DbMesh::deleteEnt(std::uint64_t entity) { db().delete_entity(Handle{entity}); }

void DbMesh::deleteEntArr(std::span<const std::uint64_t> entities) {
  for (std::uint64_t e : entities) db().delete_entity(Handle{e});
}

// ---- entity sets --------------------------------------------------------------------------

std::uint64_t DbMesh::createEntSet(bool) { return db().create_set().value; }

void DbMesh::destroyEntSet(std::uint64_t set) { db().destroy_set(Handle{set}); }

void DbMesh::addEntToSet(std::uint64_t entity, std::uint64_t set) { db().add_to_set(Handle{set}, Handle{entity}); }

void DbMesh::addEntArrToSet(std::span<const std::uint64_t> entities, std::uint64_t set) {
  for (std::uint64_t e : entities) db().add_to_set(Handle{set}, Handle{e});
}

void DbMesh::rmvEntFromSet(std::uint64_t entity, std::uint64_t set) {
  db().remove_from_set(Handle{set}, Handle{entity});
}

void DbMesh::rmvEntArrFromSet(std::span<const std::uint64_t> entities, std::uint64_t set) {
  for (std::uint64_t e : entities) db().remove_from_set(Handle{set}, Handle{e});
}

bool DbMesh::isEntContained(std::uint64_t containingSet, std::uint64_t entity) {
  return db().set_contains(Handle{containingSet}, Handle{entity});
}

void DbMesh::isEntArrContained(std::uint64_t containingSet, std::span<const std::uint64_t> entities,
                               std::vector<std::int32_t>& contained) {
  contained.resize(entities.size());
  for (std::size_t i = 0; i < entities.size(); ++i) {
    contained[i] = db().set_contains(Handle{containingSet}, Handle{entities[i]}) ? 1 : 0;
  }
}

}  // namespace meshswap::api
