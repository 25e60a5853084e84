#pragma once
// EntitySets: the storage of user entity sets (iMesh entity sets, non-ordered, no duplicates).
// Members are kept in insertion order so every listing is deterministic. A member that is
// deleted from the mesh stays listed here until the next listing, which drops it: MeshDb
// passes the liveness test in. The root set is not stored: it is the whole mesh.
#include <cstdint>
#include <functional>
#include <unordered_set>
#include <vector>

#include "db/handle.hpp"
#include "db/slots.hpp"

namespace meshswap::db {

class EntitySets {
 public:
  EntitySets();

  /// The root set: always live, holds every entity, cannot be destroyed or edited.
  Handle root() const { return root_; }
  bool is_root(Handle s) const { return s == root_; }
  bool live(Handle s) const { return slots_.live(s); }

  Handle create();
  void destroy(Handle s);
  /// Returns false if e was already a member.
  bool add(Handle s, Handle e);
  /// Returns false if e was not a member.
  bool remove(Handle s, Handle e);
  bool contains(Handle s, Handle e) const;
  /// Live members in insertion order; drops the dead ones it finds.
  const std::vector<Handle>& members(Handle s, const std::function<bool(Handle)>& entity_live);
  std::uint32_t count() const { return slots_.live_count() - 1; }

 private:
  struct Set {
    std::vector<Handle> order;
    std::unordered_set<std::uint64_t> lookup;
  };
  SlotAllocator slots_{EntityType::set};
  std::vector<Set> sets_;
  Handle root_;
};

}  // namespace meshswap::db
