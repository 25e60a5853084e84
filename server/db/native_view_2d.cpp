#include "db/native_view_2d.hpp"

#include <algorithm>
#include <cstring>

namespace meshswap::db {

NativeView2D::NativeView2D(MeshDb& db, Handle set, std::optional<TagId> tag)
    : db_(db), set_(set), whole_mesh_(db.sets().is_root(set)), tag_(tag) {}

std::vector<NativeView2D::Edge> NativeView2D::edges_in_scope() {
  std::vector<Edge> out;
  if (whole_mesh_) {
    const SlotAllocator& slots = db_.facet_slots();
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

bool NativeView2D::in_scope(Edge e) const {
  if (!whole_mesh_ && !db_.sets().contains(set_, e)) return false;
  if (!tag_ || !db_.tags().has(*tag_, e)) return !tag_;
  std::int32_t value;
  std::memcpy(&value, db_.tags().get(*tag_, e, TagType::integer, "swapAll").data(), sizeof value);
  return value != 0;
}

void NativeView2D::join_scope(Handle entity, bool is_edge) {
  if (!whole_mesh_) db_.sets().add(set_, entity);
  if (is_edge && tag_) {
    const std::int32_t one = 1;
    db_.tags().set(*tag_, entity, TagType::integer, std::as_bytes(std::span(&one, 1)), "swapAll");
  }
}

std::vector<NativeView2D::Cell> NativeView2D::replace_cells(std::span<const Cell> old_cells,
                                                            std::span<const std::array<Vertex, 3>> new_cells) {
  // A facet named by two old cells lies inside the cavity and goes; a facet named once
  // bounds the cavity and stays (even on the mesh boundary, where it has no cell for a moment).
  const ModelIndex region = db_.cell_class(old_cells[0].index());
  std::vector<std::uint32_t> kept, inner;
  for (Cell c : old_cells) {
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
  std::vector<Cell> out;
  for (const auto& cell : new_cells) {
    const std::uint32_t v[3] = {cell[0].index(), cell[1].index(), cell[2].index()};
    const std::uint32_t c = db_.create_cell_slot(v, region, region);
    out.push_back(db_.cell_slots().handle(c));
    join_scope(out.back(), false);
    for (std::uint32_t f : db_.cell_facets(c)) {
      const bool is_new = f != MeshDb::kNone && db_.facet_cells(f)[1] == MeshDb::kNone &&
                          std::find(kept.begin(), kept.end(), f) == kept.end();
      if (is_new) join_scope(db_.facet_slots().handle(f), true);
    }
  }
  return out;
}

}  // namespace meshswap::db
