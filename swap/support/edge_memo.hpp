#pragma once
// EdgeMemo: the edges (vertex pairs) on which an attempt failed, each with the TouchClock
// tick of the failure. An attempt whose outcome depends only on the tets around the edge
// fails again as long as neither end has been touched since (a swap changing those tets has
// both ends in its cavity).
#include <cstddef>
#include <functional>
#include <unordered_map>
#include <utility>

namespace meshswap::swap {

template <typename Vertex, typename Tick>
class EdgeMemo {
 public:
  void failed(Vertex a, Vertex b, Tick now) { failures_[key(a, b)] = now; }

  /// The tick of the last failure on (a, b), or 0 (none: ticks start at 1).
  Tick last_failure(Vertex a, Vertex b) const {
    const auto it = failures_.find(key(a, b));
    return it == failures_.end() ? 0 : it->second;
  }

 private:
  using Key = std::pair<Vertex, Vertex>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      const std::size_t h = std::hash<Vertex>{}(k.first);
      return h ^ (std::hash<Vertex>{}(k.second) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2));
    }
  };
  static Key key(Vertex a, Vertex b) { return b < a ? Key{b, a} : Key{a, b}; }
  std::unordered_map<Key, Tick, KeyHash> failures_;
};

}  // namespace meshswap::swap
