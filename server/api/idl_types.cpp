#include "api/idl_types.hpp"

#include <string>

#include "db/error.hpp"

namespace meshswap::api {

std::optional<db::EntityType> to_db(idl::EntityType type, const char* call) {
  switch (type) {
    case idl::EntityType::VERTEX: return db::EntityType::vertex;
    case idl::EntityType::EDGE: return db::EntityType::edge;
    case idl::EntityType::FACE: return db::EntityType::face;
    case idl::EntityType::REGION: return db::EntityType::region;
    case idl::EntityType::ALL_TYPES: return std::nullopt;
  }
  throw db::DbError(db::ErrorCode::invalid_entity_type, call,
                    "entity type " + std::to_string(static_cast<int>(type)) + " is not one of iBase's");
}

idl::EntityType to_idl(db::EntityType type) {
  switch (type) {
    case db::EntityType::vertex: return idl::EntityType::VERTEX;
    case db::EntityType::edge: return idl::EntityType::EDGE;
    case db::EntityType::face: return idl::EntityType::FACE;
    case db::EntityType::region: return idl::EntityType::REGION;
    case db::EntityType::set: break;
  }
  return idl::EntityType::ALL_TYPES;  // unreachable for entities: sets have no entity type
}

std::optional<db::Topology> to_db(idl::EntityTopology topo, const char* call) {
  switch (topo) {
    case idl::EntityTopology::POINT: return db::Topology::point;
    case idl::EntityTopology::LINE_SEGMENT: return db::Topology::line_segment;
    case idl::EntityTopology::TRIANGLE: return db::Topology::triangle;
    case idl::EntityTopology::TETRAHEDRON: return db::Topology::tetrahedron;
    case idl::EntityTopology::ALL_TOPOLOGIES: return std::nullopt;
    default: break;
  }
  throw db::DbError(db::ErrorCode::not_supported, call,
                    "topology " + std::to_string(static_cast<int>(topo)) +
                        " is not stored by this database (simplices only)");
}

idl::EntityTopology to_idl(db::Topology topo) {
  switch (topo) {
    case db::Topology::point: return idl::EntityTopology::POINT;
    case db::Topology::line_segment: return idl::EntityTopology::LINE_SEGMENT;
    case db::Topology::triangle: return idl::EntityTopology::TRIANGLE;
    case db::Topology::tetrahedron: return idl::EntityTopology::TETRAHEDRON;
  }
  return idl::EntityTopology::ALL_TOPOLOGIES;
}

db::TagType to_db(idl::TagValueType type) {
  switch (type) {
    case idl::TagValueType::BYTES: return db::TagType::bytes;
    case idl::TagValueType::INTEGER: return db::TagType::integer;
    case idl::TagValueType::DOUBLE: return db::TagType::real;
    case idl::TagValueType::ENTITY_HANDLE:
    case idl::TagValueType::ENTITY_SET_HANDLE: return db::TagType::handle;
  }
  throw db::DbError(db::ErrorCode::invalid_argument, "createTag",
                    "tag value type " + std::to_string(static_cast<int>(type)) + " is not one of iBase's");
}

idl::TagValueType to_idl(db::TagType type) {
  switch (type) {
    case db::TagType::bytes: return idl::TagValueType::BYTES;
    case db::TagType::integer: return idl::TagValueType::INTEGER;
    case db::TagType::real: return idl::TagValueType::DOUBLE;
    case db::TagType::handle: return idl::TagValueType::ENTITY_HANDLE;
  }
  return idl::TagValueType::BYTES;
}

idl::CreationStatus to_idl(db::CreationStatus status) {
  return status == db::CreationStatus::created_new ? idl::CreationStatus::NEW : idl::CreationStatus::ALREADY_EXISTED;
}

}  // namespace meshswap::api
