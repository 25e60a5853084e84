#pragma once
// The IDL's enums <-> the database's: entity types, topologies, tag types, creation status.
// A value the database cannot take is a DbError naming the call.
#include <optional>

#include "db/handle.hpp"
#include "db/tag_store.hpp"
#include "mesh.capnp.h"

namespace meshswap::api {

/// Vertex..region; nullopt for allTypes.
std::optional<db::EntityType> to_db(idl::EntityType type, const char* call);
idl::EntityType to_idl(db::EntityType type);

/// nullopt for allTopologies; not_supported for topologies the database does not store.
std::optional<db::Topology> to_db(idl::EntityTopology topo, const char* call);
idl::EntityTopology to_idl(db::Topology topo);

db::TagType to_db(idl::TagValueType type);
idl::TagValueType to_idl(db::TagType type);

idl::CreationStatus to_idl(db::CreationStatus status);

}  // namespace meshswap::api
