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
//
// A tick is 32 bits, and at most kLastTick: a swapper keeps several ticks per face and per
// tet (at 10^7 tets, 64-bit ticks held ~300 MB more), and one of them also keeps a flag in
// the lowest bit (a tick shifted up by one). 2^31 - 1 swaps of one step are far more than a
// step over the largest mesh that fits in memory makes (~1 per tet); past it, tick() throws.
#include <cstdint>
#include <stdexcept>

#include "support/entity_values.hpp"

namespace meshswap::swap {

template <typename Vertex, typename DenseIndex = NoDenseIndex>
class TouchClock {
 public:
  using Tick = std::uint32_t;
  static constexpr Tick kLastTick = (Tick{1} << 31) - 1;

  explicit TouchClock(DenseIndex index = {}) : stamps_(0, index) {}

  /// Starts a new tick: the swap about to be recorded.
  void tick() {
    if (now_ == kLastTick) throw std::length_error("TouchClock: more than 2^31 - 1 swaps in one step");
    ++now_;
  }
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
