#pragma once
// MeshInstance: one mesh as the interfaces see it — the database, and the iterators its
// clients hold. DbMesh, DbModel and DbRelations share one instance (shared_ptr), so the
// mesh lives as long as any of its interfaces.
#include <cstdint>
#include <map>
#include <memory>

#include "db/mesh_db.hpp"

namespace meshswap::api {

struct MeshInstance {
  explicit MeshInstance(int dim) : db(dim) {}
  explicit MeshInstance(db::MeshDb mesh) : db(std::move(mesh)) {}

  db::MeshDb db;
  std::map<std::uint64_t, db::EntityIterator> iterators;  // by iterator handle
  std::uint64_t next_iterator = 1;                         // 0 is never an iterator
};

}  // namespace meshswap::api
