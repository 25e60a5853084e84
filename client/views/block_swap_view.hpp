#pragma once
// BlockSwapView: the swap's view of a mesh through the IDL in the block pattern. It asks
// the interfaces for the whole mesh once, by block calls, into a LocalMesh, and answers the
// swap from that copy. Each replacement is made on the copy at once and queued; the queue
// goes to the database as a batch of a cavity stream (Mesh.streamCavities, unanswered, so the
// swap goes on while the database applies it: over a socket, at the same time) whenever it
// holds enough new cells' vertices (block_swap_view.cpp: a short first batch, then longer
// ones), and at send_queued() (a 2D pass's end). When a 3D pass asks for the facets in scope
// (their order is the database's) and at finish(), the last batch goes and the handles of the
// cells made are collected (Mesh.collectCavities). The database checks each cavity whole and
// makes it exactly as the copy made it, so both stay the same mesh and every linkage leaves
// the same mesh behind.
//
// Until finish() returns, the database may lag the copy by the replacements sent and queued;
// a view destroyed without finish() leaves the queue unsent and its stream open (and the
// mesh valid: each cavity is whole).
#include <span>
#include <vector>

#include "support/huge_pages.hpp"
#include "views/local_mesh.hpp"

namespace meshswap::views {

class BlockSwapView {
 public:
  BlockSwapView(ApiMesh api, Scope scope);

  /// The in-scope facets in the database's order (the queue is sent first).
  swap::LargeVector<Local> facets_in_scope();
  bool in_scope(Local f) const { return mesh_.facet_in_scope(f); }
  bool is_live(Local f) const { return mesh_.facet_live(f); }
  const LocalMesh& mesh() const { return mesh_; }
  /// See db::NativeScope::replace_cavity; new_cells holds dim+1 local vertices per cell.
  std::vector<Local> replace_cells(std::span<const Local> old_cells, std::span<const Local> new_cells,
                                   Local new_boundary);
  /// Sends what is queued as a batch (if anything is), and waits for nothing.
  void send_queued() { send_batch(); }
  /// Sends what is queued and closes the stream; afterwards the database holds the copy's mesh.
  void finish();

 private:
  /// Queues a cavity's old cells (before the copy's replacement reuses their ids) ...
  void queue_old(std::span<const Local> old_cells);
  /// ... and then its new cells.
  void queue_new(const LocalReplacement& r, Local new_boundary);
  /// Sends the queue as one batch of the stream (opened first, if need be).
  void send_batch();
  /// Sends the queue, and names the cells made since the last collect with their handles.
  void collect();

  ApiMesh api_;
  Scope scope_;
  bool whole_mesh_;
  LocalMesh mesh_;
  bool replaced_ = false;  // any replacement yet (before one, the load's order is the database's)
  Id stream_ = 0;          // the cavity stream, once opened
  std::size_t batch_vertices_;  // the queue is sent as a batch once it holds this many new cells' vertices
  // The queue: Mesh.streamCavities' parameters. Cells made since the last collect have no
  // handle yet; they are named by their place among those (oldMade).
  std::vector<Id> old_cells_, new_vertices_, new_boundaries_;
  std::vector<std::uint32_t> old_made_;
  std::vector<std::int32_t> old_offsets_{0}, new_offsets_{0};
  // The cells made since the last collect, in order (an id twice when the copy reused it),
  // and each cell id's place among them (1-based, its latest; 0: made before).
  std::vector<Local> made_since_collect_;
  std::vector<std::uint32_t> made_place_;
  std::vector<Id> made_, made_facets_;  // work arrays for the answer
};

}  // namespace meshswap::views
