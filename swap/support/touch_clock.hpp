#pragma once
// TouchClock: when each vertex was last in a swap's cavity, so that the swap can pass over
// what cannot have changed since it last failed there.
//
// The clock ticks once per swap; touch(v) stamps v with the current tick. A failed attempt
// records now(); a facet (an edge) none of whose vertices is stamped later than that is
// exactly as it was then, and the attempt would fail again.
//
// Invariant: a vertex never touched has stamp 0; the clock starts at tick 1, so every tick
// it has shown is later than a stamp of 0.
#include <cstdint>

#include "support/entity_values.hpp"

namespace meshswap::swap {

template <typename Vertex, typename DenseIndex = NoDenseIndex>
class TouchClock {
 public:
  using Tick = std::uint64_t;

  explicit TouchClock(DenseIndex index = {}) : stamps_(0, index) {}

  /// Starts a new tick: the swap about to be recorded.
  void tick() { ++now_; }
  void touch(Vertex v) { stamps_.set(v, now_); }
  Tick now() const { return now_; }

  /// True when v was touched at a tick after `since`.
  bool touched_after(Vertex v, Tick since) const { return stamps_.get(v) > since; }
  void prefetch(Vertex v) const { stamps_.prefetch(v); }

 private:
  Tick now_ = 1;
  EntityValues<Vertex, Tick, DenseIndex> stamps_;
};

}  // namespace meshswap::swap
