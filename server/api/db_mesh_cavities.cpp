// DbMesh: Mesh.replaceCavities — each cavity checked whole (db/cavity_check.hpp), then
// replaced the way the native views replace it (db::NativeScope::replace_cavity).
#include <string>

#include "api/db_mesh.hpp"
#include "api/db_model.hpp"
#include "db/cavity_check.hpp"
#include "db/error.hpp"
#include "db/native_scope.hpp"

namespace meshswap::api {

using db::DbError;
using db::ErrorCode;
using db::Handle;

namespace {

constexpr const char* kCall = "replaceCavities";

void check_offsets(std::span<const std::int32_t> offsets, std::size_t cavities, std::size_t total, const char* what) {
  if (offsets.size() != cavities + 1) {
    throw DbError(ErrorCode::bad_array_size, kCall, std::string(what) + " needs one entry more than newBoundaries");
  }
  if (offsets[0] != 0 || static_cast<std::size_t>(offsets[cavities]) != total) {
    throw DbError(ErrorCode::bad_array_size, kCall, std::string(what) + " must run from 0 to the number of entries");
  }
  for (std::size_t k = 0; k < cavities; ++k) {
    if (offsets[k + 1] <= offsets[k]) {
      throw DbError(ErrorCode::bad_array_size, kCall, std::string(what) + " gives cavity " + std::to_string(k) + " no entry");
    }
  }
}

}  // namespace

void DbMesh::replaceCavities(std::uint64_t set, std::uint64_t tag, std::span<const std::uint64_t> oldCells,
                             std::span<const std::uint32_t> oldMade, std::span<const std::int32_t> oldOffsets,
                             std::span<const std::uint64_t> newVertices, std::span<const std::int32_t> newOffsets,
                             std::span<const std::uint64_t> newBoundaries, std::vector<std::uint64_t>& cells,
                             std::vector<std::uint64_t>& cellFacets) {
  const std::size_t per = static_cast<std::size_t>(db().cell_size());
  const std::size_t cavities = newBoundaries.size();
  if (oldMade.size() != oldCells.size()) throw DbError(ErrorCode::bad_array_size, kCall, "oldMade and oldCells differ in length");
  if (newVertices.size() % per != 0) {
    throw DbError(ErrorCode::bad_array_size, kCall, "newVertices is not a multiple of " + std::to_string(per));
  }
  check_offsets(oldOffsets, cavities, oldCells.size(), "oldOffsets");
  check_offsets(newOffsets, cavities, newVertices.size() / per, "newOffsets");
  std::optional<db::TagId> scope_tag;
  if (tag != 0) {
    scope_tag = static_cast<db::TagId>(tag);
    if (tag > UINT32_MAX || db().tags().info(*scope_tag, kCall).type != db::TagType::integer) {
      throw DbError(ErrorCode::invalid_tag_handle, kCall, "the scope's tag is not an integer tag");
    }
  }
  db::NativeScope scope(db(), live_set(set, kCall), scope_tag);
  // The checks find facets on cells (MeshDb::find_facet) and the replacements among their
  // cavity's: keeping the index up to date for every facet made and dropped is wasted.
  db().let_facet_index_lapse();
  cells.clear();
  cellFacets.clear();
  std::vector<Handle> old;
  std::vector<std::uint32_t> old_slots;
  std::vector<std::array<std::uint32_t, 4>> made;
  for (std::size_t k = 0; k < cavities; ++k) {
    const auto what = [k] { return "cavity " + std::to_string(k); };
    old.clear();
    old_slots.clear();
    for (auto i = static_cast<std::size_t>(oldOffsets[k]); i < static_cast<std::size_t>(oldOffsets[k + 1]); ++i) {
      if (oldMade[i] > cells.size()) {
        throw DbError(ErrorCode::invalid_argument, kCall, what() + ": oldMade names a cell this call has not made");
      }
      const Handle h{oldMade[i] > 0 ? cells[oldMade[i] - 1] : oldCells[i]};
      if (h.kind() != db().cell_type() || !db().cell_slots().live(h)) {
        throw DbError(ErrorCode::invalid_entity_handle, kCall, what() + ": an old cell is not a live cell of this mesh");
      }
      old.push_back(h);
      old_slots.push_back(h.index());
    }
    made.assign(static_cast<std::size_t>(newOffsets[k + 1] - newOffsets[k]), {db::MeshDb::kNone, db::MeshDb::kNone,
                                                                                db::MeshDb::kNone, db::MeshDb::kNone});
    for (std::size_t c = 0; c < made.size(); ++c) {
      for (std::size_t i = 0; i < per; ++i) {
        const Handle v{newVertices[(static_cast<std::size_t>(newOffsets[k]) + c) * per + i]};
        if (v.kind() != db::EntityType::vertex || !db().vertex_slots().live(v)) {
          throw DbError(ErrorCode::invalid_entity_handle, kCall, what() + ": a new cell's vertex is not a live vertex");
        }
        made[c][i] = v.index();
      }
    }
    const db::ModelIndex boundary = model_index(db().model(), newBoundaries[k], kCall);
    db::check_cavity(db(), old_slots, made, boundary, kCall, k);
    for (Handle c : scope.replace_cavity(old, made, boundary)) {
      cells.push_back(c.value);
      for (std::size_t i = 0; i < per; ++i) cellFacets.push_back(db().facet_slots().handle(db().cell_facets(c.index())[i]).value);
    }
  }
}

}  // namespace meshswap::api
