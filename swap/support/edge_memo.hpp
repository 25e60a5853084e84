#pragma once
// EdgeMemo: the edges (vertex pairs) on which an attempt failed, each with the TouchClock
// tick of the failure. An attempt whose outcome depends only on the tets around the edge
// fails again as long as neither end has been touched since (a swap changing those tets has
// both ends in its cavity).
//
// A memo, not a record: a direct-mapped table of fixed size, where a failure may overwrite
// an older one on another edge. Forgetting only costs a retry, so the table needs no
// allocation per entry and its memory stays bounded.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "support/huge_pages.hpp"

namespace meshswap::swap {

template <typename Vertex, typename Tick>
class EdgeMemo {
 public:
  static constexpr std::size_t kDefaultSlots = 1024;
  static constexpr std::size_t kMaxSlots = std::size_t{1} << 22;

  explicit EdgeMemo(std::size_t slots = kDefaultSlots) { resize(slots); }

  /// Room for about `slots` edges (rounded up to a power of two); forgets every failure.
  void resize(std::size_t slots) {
    std::size_t size = 1024;
    while (size < slots) size *= 2;
    table_.assign(size, Entry{});
  }
  std::size_t slots() const { return table_.size(); }
  /// Grows (and forgets) only when asked for more room than it has, up to kMaxSlots.
  void reserve(std::size_t edges) {
    if (edges > slots() && slots() < kMaxSlots) resize(std::min(edges, kMaxSlots));
  }

  void failed(Vertex a, Vertex b, Tick now) {
    order(a, b);
    table_[slot_of(a, b)] = {a, b, now};
  }

  /// The tick of the last failure on (a, b) still remembered, or 0 (none: ticks start at 1).
  Tick last_failure(Vertex a, Vertex b) const {
    order(a, b);
    const Entry& e = table_[slot_of(a, b)];
    return e.tick != 0 && e.a == a && e.b == b ? e.tick : 0;
  }

 private:
  struct Entry {
    Vertex a{}, b{};
    Tick tick = 0;
  };
  static void order(Vertex& a, Vertex& b) {
    if (b < a) std::swap(a, b);
  }
  std::size_t slot_of(Vertex a, Vertex b) const {
    const std::uint64_t h = std::uint64_t{std::hash<Vertex>{}(a)} * 0x9E3779B97F4A7C15ull ^
                            std::uint64_t{std::hash<Vertex>{}(b)} * 0xC2B2AE3D27D4EB4Full;
    return static_cast<std::size_t>(h ^ (h >> 31)) & (table_.size() - 1);
  }
  LargeVector<Entry> table_;
};

}  // namespace meshswap::swap
