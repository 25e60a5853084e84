#pragma once
// MeshInstance: one mesh as the interfaces see it — the database, and the iterators its
// clients hold. DbMesh, DbModel and DbRelations share one instance (shared_ptr), so the
// mesh lives as long as any of its interfaces.
//
// A cavity stream's batches are applied on a thread of the instance's own while its caller
// goes on (in_background; a server's instances apply them at once instead). Invariant: the
// database, and the streams being applied, are touched by that thread alone until the batches
// are done; every other access goes through db(), cavity_streams() or iterators() (an
// iterator reads the database), which wait for them — except queueing a batch on a stream
// (stream_to_queue_on), which reads only what the batches leave alone.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "api/background_job.hpp"
#include "db/mesh_db.hpp"

namespace meshswap::api {

/// A cavity stream's state (Mesh.openCavityStream): where it puts new entities, the cells made
/// since the last collect (their handles, and dim+1 facets each), and its failure, once it has
/// failed (then nothing more is applied).
/// `set`, `tag` and `batches` are the caller's thread's; the rest is the batches' while they run.
struct CavityStream {
  std::uint64_t set = 0;
  std::uint64_t tag = 0;
  std::size_t batches = 0;  // streamCavities calls so far
  std::vector<std::uint64_t> cells, cell_facets;
  std::optional<std::pair<int, std::string>> failure;  // error code, message
  std::atomic<bool> failed{false};  // set once `failure` is, for a caller that does not wait
};

class MeshInstance {
 public:
  explicit MeshInstance(int dim) : db_(dim) {}
  explicit MeshInstance(db::MeshDb mesh) : db_(std::move(mesh)) {}

  /// The database, once no batch is being applied to it.
  db::MeshDb& db() {
    batches_.wait_idle();
    return db_;
  }
  /// The cavity streams by handle, once no batch is being applied to one of them.
  std::map<std::uint64_t, CavityStream>& cavity_streams() {
    batches_.wait_idle();
    return cavity_streams_;
  }
  /// The stream to queue a batch on (null: none), without waiting for the batches in hand:
  /// streams are opened and closed through cavity_streams() only, and a batch only reads its
  /// stream's set and tag and leaves its count alone.
  CavityStream* stream_to_queue_on(std::uint64_t handle) {
    const auto found = cavity_streams_.find(handle);
    return found == cavity_streams_.end() ? nullptr : &found->second;
  }
  /// The iterators by handle, once no batch is being applied.
  std::map<std::uint64_t, db::EntityIterator>& iterators() {
    batches_.wait_idle();
    return iterators_;
  }
  /// Whether a stream's batch is applied at once, on the caller's thread (a server's
  /// instances: batches_on_callers_thread()), rather than by in_background.
  bool batches_at_once() const { return on_callers_thread_; }
  /// For a server: its event loop already runs beside its clients, in a process of its own,
  /// and a thread more would only compete with them for the cores.
  void batches_on_callers_thread() { on_callers_thread_ = true; }
  /// Runs a stream's batch (the job: it may use the accessors above, and must not throw) on the
  /// instance's thread, after the batch before.
  void in_background(std::function<void()> job) { batches_.start(std::move(job)); }
  /// Returns once the batch in hand, if any, is applied.
  void finish_batch() { batches_.wait_idle(); }

  std::uint64_t next_iterator = 1;       // 0 is never an iterator
  std::uint64_t next_cavity_stream = 1;  // 0 is never a stream

 private:
  db::MeshDb db_;
  std::map<std::uint64_t, CavityStream> cavity_streams_;
  std::map<std::uint64_t, db::EntityIterator> iterators_;
  bool on_callers_thread_ = false;
  BackgroundJob batches_;  // last: stopped before what its jobs touch goes
};

}  // namespace meshswap::api
