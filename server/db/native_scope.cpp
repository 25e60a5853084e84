#include "db/native_scope.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>

namespace meshswap::db {

NativeScope::NativeScope(MeshDb& db, Handle set, std::optional<TagId> tag)
    : db_(db), set_(set), whole_mesh_(db.sets().is_root(set)), tag_(tag) {}

swap::LargeVector<Handle> NativeScope::facets_in_scope() {
  swap::LargeVector<Handle> out;
  if (whole_mesh_) {
    const SlotAllocator& slots = db_.facet_slots();
    out.reserve(slots.live_count());  // at most that many, grown once (10^7 tets: 170 MB)
    for (std::uint32_t f = 0; f < slots.size(); ++f) {
      if (slots.live(f) && in_scope(slots.handle(f))) out.push_back(slots.handle(f));
    }
    return out;
  }
  for (Handle h : db_.set_members(set_)) {
    if (h.kind() == db_.facet_type() && in_scope(h)) out.push_back(h);
  }
  return out;
}

bool NativeScope::in_scope(Handle facet) const {
  if (!whole_mesh_ && !db_.sets().contains(set_, facet)) return false;
  if (!tag_ || !db_.tags().has(*tag_, facet)) return !tag_;
  std::int32_t value;
  std::memcpy(&value, db_.tags().get(*tag_, facet, TagType::integer, "swapAll").data(), sizeof value);
  return value != 0;
}

void NativeScope::join_scope(Handle entity, bool is_facet) {
  if (!whole_mesh_) db_.sets().add(set_, entity);
  if (is_facet && tag_) {
    const std::int32_t one = 1;
    db_.tags().set(*tag_, entity, TagType::integer, std::as_bytes(std::span(&one, 1)), "swapAll");
  }
}

std::vector<Handle> NativeScope::replace_cavity(std::span<const Handle> old_cells,
                                                std::span<const std::array<std::uint32_t, 4>> new_cells,
                                                ModelIndex new_boundary) {
  std::vector<Handle> out;
  out.reserve(new_cells.size());
  replace_cavity(old_cells, new_cells, new_boundary, out);
  return out;
}

void NativeScope::replace_cavity(std::span<const Handle> old_cells,
                                 std::span<const std::array<std::uint32_t, 4>> new_cells, ModelIndex new_boundary,
                                 std::vector<Handle>& out) {
  // A facet named by two old cells lies inside the cavity and goes; a facet named once
  // bounds the cavity and stays (even on the mesh boundary, where it has no cell for a moment).
  const ModelIndex region = db_.cell_class(old_cells[0].index());
  auto& [kept, inner, created, nearby] = scratch_;
  kept.clear();
  inner.clear();
  created.clear();
  nearby.clear();
  for (Handle c : old_cells) {
    for (std::uint32_t f : db_.cell_facets(c.index())) {
      if (f == MeshDb::kNone) continue;
      auto seen = std::find(kept.begin(), kept.end(), f);
      if (seen == kept.end()) {
        kept.push_back(f);
      } else {
        kept.erase(seen);
        inner.push_back(f);
      }
    }
    db_.delete_cell_slot(c.index());
  }
  for (std::uint32_t f : inner) db_.delete_facet_slot(f);
  // The new cells are made on the kept facets and on facets they make themselves, nothing
  // else (the cavity touches no facet outside it), so facets are found among those.
  for (std::uint32_t f : kept) nearby.emplace_back(FacetIndex::key_of(db_.facet_vertices(f).data(), db_.dim()), f);
  for (const auto& cell : new_cells) {
    const std::uint32_t c = db_.create_cell_slot_among(cell.data(), region, region, nearby);
    out.push_back(db_.cell_slots().handle(c));
    join_scope(out.back(), false);
    for (std::uint32_t f : db_.cell_facets(c)) {
      const bool is_new = f != MeshDb::kNone && db_.facet_cells(f)[1] == MeshDb::kNone &&
                          std::find(kept.begin(), kept.end(), f) == kept.end();
      if (is_new) created.push_back(f);
    }
  }
  for (std::uint32_t f : created) {
    if (db_.facet_cells(f)[1] == MeshDb::kNone) {
      assert(new_boundary != kUnclassified && "a replacement made a boundary facet with no model face for it");
      db_.set_classification(db_.facet_slots().handle(f), new_boundary);
    }
    join_scope(db_.facet_slots().handle(f), true);
  }
  // Cavity facets left without a cell (a boundary reconfiguration replaced them) go too.
  for (std::uint32_t f : kept) {
    if (db_.facet_cells(f)[0] == MeshDb::kNone) db_.delete_facet_slot(f);
  }
}

}  // namespace meshswap::db
