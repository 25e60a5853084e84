// MeshDb: adjacency, iteration and entity sets (the read side of the checked API).
#include <algorithm>

#include "db/error.hpp"
#include "db/mesh_db.hpp"

namespace meshswap::db {

std::vector<Handle> MeshDb::adjacent(Handle h, EntityType target) const {
  std::vector<Handle> out;
  append_adjacent(h, target, out);
  return out;
}

namespace {

// An adjacent entity as the list wants it: the handle, or its value (the IDL's Id).
void put(std::vector<Handle>& out, Handle h) { out.push_back(h); }
void put(std::vector<std::uint64_t>& out, Handle h) { out.push_back(h.value); }
bool names(Handle listed, Handle h) { return listed == h; }
bool names(std::uint64_t listed, Handle h) { return listed == h.value; }

}  // namespace

template <typename Out>
void MeshDb::append_adjacent_to(Handle h, EntityType target, Out& out) const {
  const char* call = "getEntAdj";
  check(h, call);
  const std::uint32_t i = h.index();
  const EntityType from = h.kind();
  const auto first = static_cast<std::ptrdiff_t>(out.size());  // h's own entries start here
  if (target == from || (target != EntityType::vertex && target != facet_type() && target != cell_type())) {
    throw DbError(ErrorCode::not_supported, call,
                  "adjacency of type " + std::to_string(type_dimension(from)) + " to type " +
                      std::to_string(type_dimension(target)) + " is not stored in a " + std::to_string(dim_) +
                      "D mesh");
  }
  auto add_vertices = [&](const auto& verts, int n) {
    for (int k = 0; k < n; ++k) put(out, vslots_.handle(verts[static_cast<std::size_t>(k)]));
  };
  if (from == cell_type()) {
    if (target == EntityType::vertex) add_vertices(cverts_[i], dim_ + 1);
    else for (int k = 0; k <= dim_; ++k) put(out, fslots_.handle(cfacets_[i][static_cast<std::size_t>(k)]));
  } else if (from == facet_type()) {
    if (target == EntityType::vertex) add_vertices(fverts_[i], dim_);
    else for (std::uint32_t c : fcells_[i]) if (c != kNone) put(out, cslots_.handle(c));
  } else if (target == cell_type()) {
    for (std::uint32_t c : vcells_[i]) put(out, cslots_.handle(c));
  } else {
    for (std::uint32_t c : vcells_[i]) {
      for (int k = 0; k <= dim_; ++k) {
        const std::uint32_t f = cfacets_[c][static_cast<std::size_t>(k)];
        const auto& fv = fverts_[f];
        const bool has_vertex = std::find(fv.begin(), fv.begin() + dim_, i) != fv.begin() + dim_;
        const Handle fh = fslots_.handle(f);
        const auto names_fh = [&](const auto& listed) { return names(listed, fh); };
        if (has_vertex && std::none_of(out.begin() + first, out.end(), names_fh)) put(out, fh);
      }
    }
  }
}

void MeshDb::append_adjacent(Handle h, EntityType target, std::vector<Handle>& out) const {
  append_adjacent_to(h, target, out);
}

void MeshDb::append_adjacent_values(Handle h, EntityType target, std::vector<std::uint64_t>& out) const {
  append_adjacent_to(h, target, out);
}

EntityIterator MeshDb::begin_iteration(Handle set, EntityType type, std::optional<Topology> topology) {
  const char* call = "initEntIter";
  if (!sets_.live(set)) throw DbError(ErrorCode::invalid_entityset_handle, call, "not a live entity set");
  EntityIterator it;
  it.type = type;
  it.topology = topology;
  if (!sets_.is_root(set)) {
    it.over_set = true;
    for (Handle e : sets_.members(set, [this](Handle x) { return is_live(x); })) {
      if (e.kind() == type) it.members.push_back(e);
    }
  }
  return it;
}

bool MeshDb::iterates_anything(const EntityIterator& it) const {
  const bool type_stored = it.type == EntityType::vertex || it.type == facet_type() || it.type == cell_type();
  return type_stored && (!it.topology || *it.topology == simplex_topology(type_dimension(it.type)));
}

void MeshDb::drain(EntityIterator& it, std::vector<Handle>& out) const {
  if (!iterates_anything(it)) return;
  if (it.over_set) {
    for (; it.cursor < it.members.size(); ++it.cursor) {
      if (is_live(it.members[it.cursor])) out.push_back(it.members[it.cursor]);
    }
    return;
  }
  const SlotAllocator& slots = slots_of(it.type);
  for (; it.cursor < slots.size(); ++it.cursor) {
    if (slots.live(it.cursor)) out.push_back(slots.handle(it.cursor));
  }
}

bool MeshDb::next(EntityIterator& it, Handle& out) const {
  if (!iterates_anything(it)) return false;
  if (it.over_set) {
    while (it.cursor < it.members.size()) {
      const Handle h = it.members[it.cursor++];
      if (is_live(h)) {
        out = h;
        return true;
      }
    }
    return false;
  }
  const SlotAllocator& slots = slots_of(it.type);
  while (it.cursor < slots.size()) {
    const std::uint32_t slot = it.cursor++;
    if (slots.live(slot)) {
      out = slots.handle(slot);
      return true;
    }
  }
  return false;
}

void MeshDb::destroy_set(Handle set) {
  if (!sets_.live(set) || sets_.is_root(set)) {
    throw DbError(ErrorCode::invalid_entityset_handle, "destroyEntSet", "not a live user set");
  }
  tags_.forget(set);
  sets_.destroy(set);
}

void MeshDb::add_to_set(Handle set, Handle entity) {
  const char* call = "addEntToSet";
  if (!sets_.live(set) || sets_.is_root(set)) {
    throw DbError(ErrorCode::invalid_entityset_handle, call, "not a live user set");
  }
  check(entity, call);
  sets_.add(set, entity);
}

void MeshDb::remove_from_set(Handle set, Handle entity) {
  const char* call = "rmvEntFromSet";
  if (!sets_.live(set) || sets_.is_root(set)) {
    throw DbError(ErrorCode::invalid_entityset_handle, call, "not a live user set");
  }
  check(entity, call);
  sets_.remove(set, entity);
}

bool MeshDb::set_contains(Handle set, Handle entity) const {
  const char* call = "isEntContained";
  if (!sets_.live(set)) throw DbError(ErrorCode::invalid_entityset_handle, call, "not a live entity set");
  if (!is_live(entity)) return false;
  return sets_.is_root(set) || sets_.contains(set, entity);
}

std::vector<Handle> MeshDb::set_members(Handle set) {
  const char* call = "getEntities";
  if (!sets_.live(set)) throw DbError(ErrorCode::invalid_entityset_handle, call, "not a live entity set");
  if (!sets_.is_root(set)) return sets_.members(set, [this](Handle x) { return is_live(x); });
  std::vector<Handle> out;
  for (EntityType t : {EntityType::vertex, facet_type(), cell_type()}) {
    const SlotAllocator& slots = slots_of(t);
    for (std::uint32_t s = 0; s < slots.size(); ++s) {
      if (slots.live(s)) out.push_back(slots.handle(s));
    }
  }
  return out;
}

}  // namespace meshswap::db
