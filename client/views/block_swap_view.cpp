#include "views/block_swap_view.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace meshswap::views {

namespace {

// A queue this long (vertex handles of new cells, 64 KiB; ~650 cavities of a 3D swap) is sent
// as one batch: small enough for a socket's buffer, so that it leaves at once and the database
// starts on it while the swap makes the next, and so that the last batch of a pass, which the
// swap waits for, is short (twice as long made the remote block pattern of Circle and Rand1
// 10-30% slower); large enough that the calls cost nothing beside the cavities.
constexpr std::size_t kBatchVertices = std::size_t{1} << 13;
// The first batch after the database has caught up (the stream's start, a collect) is
// shorter, and each next one twice as long up to kBatchVertices, so that the database starts
// early rather than after ~1,400 cavities of a 2D swap.
constexpr std::size_t kFirstBatchVertices = std::size_t{1} << 9;

}  // namespace

BlockSwapView::BlockSwapView(ApiMesh api, Scope scope)
    : api_(api),
      scope_(scope),
      whole_mesh_(scope.set == 0 || scope.set == api.mesh.getRootSet()),
      mesh_(api, scope),
      batch_vertices_(kFirstBatchVertices) {
  if (scope_.set == 0) scope_.set = api_.mesh.getRootSet();
}

swap::LargeVector<Local> BlockSwapView::facets_in_scope() {
  swap::LargeVector<Local> out;
  if (!replaced_ && whole_mesh_) {
    // The copy's facets are numbered in the database's order, and nothing has changed yet.
    for (Local f = 0; f < mesh_.facet_count(); ++f) {
      if (mesh_.facet_live(f) && mesh_.facet_in_scope(f)) out.push_back(f);
    }
    return out;
  }
  collect();
  std::vector<Id> all;
  api_.mesh.getEntities(scope_.set, type_of_dimension(mesh_.dim() - 1), idl::EntityTopology::ALL_TOPOLOGIES, all);
  const std::vector<Local> local = mesh_.facets_of(all);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (local[i] == kNoLocal) {
      throw std::runtime_error("Mesh.getEntities: facet " + std::to_string(all[i]) +
                               " is not one this swap knows (is another client changing the mesh?)");
    }
    if (mesh_.facet_in_scope(local[i])) out.push_back(local[i]);
  }
  return out;
}

std::vector<Local> BlockSwapView::replace_cells(std::span<const Local> old_cells, std::span<const Local> new_cells,
                                                Local new_boundary) {
  replaced_ = true;
  queue_old(old_cells);
  LocalReplacement r = mesh_.replace(old_cells, new_cells, new_boundary);
  queue_new(r, new_boundary);
  if (new_vertices_.size() >= batch_vertices_) send_batch();
  return std::move(r.made);
}

// An old cell the database has named goes by its handle; one made since the last collect, by
// its place among the cells made since (oldMade, 1-based).
void BlockSwapView::queue_old(std::span<const Local> old_cells) {
  for (Local c : old_cells) {
    const Id h = mesh_.cell_handle(c);
    old_cells_.push_back(h);
    old_made_.push_back(h != 0 ? 0 : made_place_[c]);
  }
  old_offsets_.push_back(static_cast<std::int32_t>(old_cells_.size()));
}

void BlockSwapView::queue_new(const LocalReplacement& r, Local new_boundary) {
  const auto per = static_cast<std::size_t>(mesh_.dim() + 1);
  if (made_place_.size() < mesh_.cell_count()) made_place_.resize(mesh_.cell_count(), 0);
  for (Local c : r.made) {
    for (std::size_t i = 0; i < per; ++i) new_vertices_.push_back(mesh_.vertex_handle(mesh_.cell(c).vertices[i]));
    made_since_collect_.push_back(c);
    made_place_[c] = static_cast<std::uint32_t>(made_since_collect_.size());
  }
  new_offsets_.push_back(static_cast<std::int32_t>(new_vertices_.size() / per));
  new_boundaries_.push_back(r.new_boundary ? mesh_.model_handle(new_boundary) : 0);
}

void BlockSwapView::send_batch() {
  if (new_boundaries_.empty()) return;
  if (stream_ == 0) stream_ = api_.mesh.openCavityStream(scope_.set, scope_.tag.value_or(0));
  api_.mesh.streamCavities(stream_, old_cells_, old_made_, old_offsets_, new_vertices_, new_offsets_,
                           new_boundaries_);
  old_cells_.clear();
  old_made_.clear();
  new_vertices_.clear();
  new_boundaries_.clear();
  old_offsets_.assign(1, 0);
  new_offsets_.assign(1, 0);
  batch_vertices_ = std::min(2 * batch_vertices_, kBatchVertices);
}

// A cell id the copy reused is named by its latest cell only: the earlier one is gone.
void BlockSwapView::collect() {
  if (made_since_collect_.empty()) return;
  send_batch();
  api_.mesh.collectCavities(stream_, made_, made_facets_);
  batch_vertices_ = kFirstBatchVertices;
  const auto per = static_cast<std::size_t>(mesh_.dim() + 1);
  const std::size_t expected = made_since_collect_.size();
  if (made_.size() != expected || made_facets_.size() != per * expected) {
    throw std::runtime_error("Mesh.collectCavities: answered for " + std::to_string(made_.size()) + " cells, " +
                             std::to_string(expected) + " were made");
  }
  for (std::size_t j = 0; j < expected; ++j) {
    const Local c = made_since_collect_[j];
    if (made_place_[c] != j + 1) continue;
    made_place_[c] = 0;
    mesh_.set_cell_handle(c, made_[j]);
    for (std::size_t i = 0; i < per; ++i) mesh_.name_facet(mesh_.cell(c).facets[i], made_facets_[per * j + i]);
  }
  made_since_collect_.clear();
}

void BlockSwapView::finish() {
  collect();
  if (stream_ == 0) return;
  api_.mesh.closeCavityStream(stream_);
  stream_ = 0;
}

}  // namespace meshswap::views
