// DbMesh: Mesh.replaceCavities and the cavity streams — each cavity checked whole
// (db/cavity_check.hpp), then replaced the way the native views replace it
// (db::NativeScope::replace_cavity).
#include <memory>
#include <new>
#include <optional>
#include <string>

#include "api/cavity_lists.hpp"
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

/// The scope's tag (0: none), which must be an integer tag.
std::optional<db::TagId> scope_tag_of(const db::MeshDb& db, std::uint64_t tag, const char* call) {
  if (tag == 0) return std::nullopt;
  if (tag > UINT32_MAX || db.tags().info(static_cast<db::TagId>(tag), call).type != db::TagType::integer) {
    throw DbError(ErrorCode::invalid_tag_handle, call, "the scope's tag is not an integer tag");
  }
  return static_cast<db::TagId>(tag);
}

/// A failed stream's failure, as an error of this call.
void raise_failure_of(const CavityStream& s, const char* call) {
  if (s.failure) throw DbError(static_cast<ErrorCode>(s.failure->first), call, s.failure->second);
}

}  // namespace

void DbMesh::replaceCavities(std::uint64_t set, std::uint64_t tag, std::span<const std::uint64_t> oldCells,
                             std::span<const std::uint32_t> oldMade, std::span<const std::int32_t> oldOffsets,
                             std::span<const std::uint64_t> newVertices, std::span<const std::int32_t> newOffsets,
                             std::span<const std::uint64_t> newBoundaries, std::vector<std::uint64_t>& cells,
                             std::vector<std::uint64_t>& cellFacets) {
  cells.clear();
  cellFacets.clear();
  apply_cavities(set, tag, {oldCells, oldMade, oldOffsets, newVertices, newOffsets, newBoundaries}, cells, cellFacets,
                 kCall);
}

void DbMesh::apply_cavities(std::uint64_t set, std::uint64_t tag, const Cavities& in, std::vector<std::uint64_t>& cells,
                            std::vector<std::uint64_t>& cellFacets, const char* call) {
  db::MeshDb& mesh = db();  // once: on the instance's thread each db() asks whether to wait
  const std::size_t per = static_cast<std::size_t>(mesh.cell_size());
  const std::size_t cavities = check_cavity_lists(in, per, call);
  db::NativeScope scope(mesh, live_set(set, call), scope_tag_of(mesh, tag, call));
  // The checks find facets on cells (MeshDb::find_facet) and the replacements among their
  // cavity's: keeping the index up to date for every facet made and dropped is wasted.
  mesh.let_facet_index_lapse();
  std::vector<Handle> old;
  std::vector<std::uint32_t> old_slots;
  std::vector<std::array<std::uint32_t, 4>> made;
  std::vector<Handle> made_cells;
  db::CavityChecker checker;
  for (std::size_t k = 0; k < cavities; ++k) {
    const auto what = [k] { return "cavity " + std::to_string(k); };
    old.clear();
    old_slots.clear();
    for (auto i = static_cast<std::size_t>(in.oldOffsets[k]); i < static_cast<std::size_t>(in.oldOffsets[k + 1]); ++i) {
      if (in.oldMade[i] > cells.size()) {
        throw DbError(ErrorCode::invalid_argument, call, what() + ": oldMade names a cell it has not made");
      }
      const Handle h{in.oldMade[i] > 0 ? cells[in.oldMade[i] - 1] : in.oldCells[i]};
      if (h.kind() != mesh.cell_type() || !mesh.cell_slots().live(h)) {
        throw DbError(ErrorCode::invalid_entity_handle, call, what() + ": an old cell is not a live cell of this mesh");
      }
      old.push_back(h);
      old_slots.push_back(h.index());
    }
    made.assign(static_cast<std::size_t>(in.newOffsets[k + 1] - in.newOffsets[k]),
                {db::MeshDb::kNone, db::MeshDb::kNone, db::MeshDb::kNone, db::MeshDb::kNone});
    for (std::size_t c = 0; c < made.size(); ++c) {
      for (std::size_t i = 0; i < per; ++i) {
        const Handle v{in.newVertices[(static_cast<std::size_t>(in.newOffsets[k]) + c) * per + i]};
        if (v.kind() != db::EntityType::vertex || !mesh.vertex_slots().live(v)) {
          throw DbError(ErrorCode::invalid_entity_handle, call, what() + ": a new cell's vertex is not a live vertex");
        }
        made[c][i] = v.index();
      }
    }
    const db::ModelIndex boundary = model_index(mesh.model(), in.newBoundaries[k], call);
    checker.check(mesh, old_slots, made, boundary, call, k);
    made_cells.clear();
    scope.replace_cavity(old, made, boundary, made_cells);
    for (Handle c : made_cells) {
      cells.push_back(c.value);
      for (std::size_t i = 0; i < per; ++i) cellFacets.push_back(mesh.facet_slots().handle(mesh.cell_facets(c.index())[i]).value);
    }
  }
}

// ---- cavity streams -------------------------------------------------------------------------

std::uint64_t DbMesh::openCavityStream(std::uint64_t set, std::uint64_t tag) {
  const char* call = "openCavityStream";
  live_set(set, call);
  scope_tag_of(db(), tag, call);
  const std::uint64_t handle = instance_->next_cavity_stream++;
  CavityStream& s = instance_->cavity_streams()[handle];
  s.set = set;
  s.tag = tag;
  return handle;
}

CavityStream& DbMesh::cavity_stream(std::uint64_t stream, const char* call) {
  auto& streams = instance_->cavity_streams();
  const auto found = streams.find(stream);
  if (found == streams.end()) {
    throw DbError(ErrorCode::invalid_argument, call, "no such cavity stream (never opened, or closed)");
  }
  return found->second;
}

DbMesh::CavityBatch::CavityBatch(const Cavities& in)
    : oldCells(in.oldCells.begin(), in.oldCells.end()),
      oldMade(in.oldMade.begin(), in.oldMade.end()),
      oldOffsets(in.oldOffsets.begin(), in.oldOffsets.end()),
      newVertices(in.newVertices.begin(), in.newVertices.end()),
      newOffsets(in.newOffsets.begin(), in.newOffsets.end()),
      newBoundaries(in.newBoundaries.begin(), in.newBoundaries.end()) {}

// A failed stream stays failed: the batches after the failure were sent on the assumption
// that it had not failed, so none of them may be applied. The batch is copied and queued for
// the instance's thread while the caller goes on (a server's: applied at once, uncopied); a
// failure is raised by the stream's first call after it is known (collectCavities and
// closeCavityStream wait for the batches; streamCavities looks at `failed` only).
void DbMesh::streamCavities(std::uint64_t stream, std::span<const std::uint64_t> oldCells,
                            std::span<const std::uint32_t> oldMade, std::span<const std::int32_t> oldOffsets,
                            std::span<const std::uint64_t> newVertices, std::span<const std::int32_t> newOffsets,
                            std::span<const std::uint64_t> newBoundaries) {
  const char* call = "streamCavities";
  CavityStream* queued_on = instance_->stream_to_queue_on(stream);
  if (queued_on == nullptr || queued_on->failed.load(std::memory_order_acquire)) {
    raise_failure_of(cavity_stream(stream, call), call);  // waits for the batches in hand
  }
  CavityStream& s = *queued_on;
  const Cavities in{oldCells, oldMade, oldOffsets, newVertices, newOffsets, newBoundaries};
  const std::size_t number = s.batches++;
  if (instance_->batches_at_once()) {
    apply_batch(s, stream, number, in);
    return;
  }
  auto batch = std::make_shared<const CavityBatch>(in);
  instance_->in_background([this, &s, stream, number, batch] { apply_batch(s, stream, number, batch->spans()); });
}

void DbMesh::apply_batch(CavityStream& s, std::uint64_t stream, std::size_t number, const Cavities& batch) noexcept {
  const char* call = "streamCavities";
  if (s.failure) return;  // sent before the failure was known: not applied
  const auto fail = [&](int code, const char* what) {
    s.failure.emplace(code, "cavity stream " + std::to_string(stream) + " failed in batch " + std::to_string(number) +
                                ": " + what);
    s.failed.store(true, std::memory_order_release);
  };
  try {
    apply_cavities(s.set, s.tag, batch, s.cells, s.cell_facets, call);
  } catch (const glue::ApiError& e) {
    fail(e.code(), e.what());
  } catch (const std::bad_alloc& e) {
    fail(static_cast<int>(ErrorCode::memory_allocation_failed), e.what());
  } catch (const std::exception& e) {
    fail(static_cast<int>(ErrorCode::failure), e.what());
  }
}

void DbMesh::collectCavities(std::uint64_t stream, std::vector<std::uint64_t>& cells,
                             std::vector<std::uint64_t>& cellFacets) {
  const char* call = "collectCavities";
  CavityStream& s = cavity_stream(stream, call);
  raise_failure_of(s, call);
  cells.swap(s.cells);
  cellFacets.swap(s.cell_facets);
  s.cells.clear();
  s.cell_facets.clear();
}

void DbMesh::closeCavityStream(std::uint64_t stream) {
  cavity_stream(stream, "closeCavityStream");
  instance_->cavity_streams().erase(stream);
}

}  // namespace meshswap::api
