#pragma once
// WorstFirstQueue: faces waiting to be tried, the one next to the worst tet first, block by
// block.
//
// A face is pushed with a key, the worst quality of its tets at that moment. The key of a
// face changes only when a swap replaces one of its tets, and every face of a new tet is
// pushed again with its new key; so an entry whose key no longer matches the face is stale
// (a fresher entry exists, or the face is gone) and is dropped by the caller. Equal keys pop
// in push order, so the order of work depends only on the mesh.
//
// Blocks: a face may also belong to a block (0, 1, 2 ...; block_grid.hpp: where it lies), and
// faces pop by (block, key, push order): one block is worked on worst first until nothing is
// left in it, then the next. A face pushed into a block already done pops at once (lowest
// block first); one pushed into a block to come waits for it. Worst first over a whole large
// mesh is no order in memory, and each try waits for memory; within a block of ~10^4 faces
// what it reads stays in the cache. With every face in block 0, it is plain worst first.
//
// A pass starts with every face at once (start()): those are sorted once, by block then key,
// and popped from the front of the array; faces pushed later wait in a heap. Each pop takes
// the smaller of the two fronts by (block, key, push order), a total order, so this pops
// exactly what one heap would. (Every starting face was pushed before every face in the heap.)
//
// A caller may hold some starting faces back, ones it knows would be dropped when popped,
// and revive() any of them later, while its place is still to come: it waits in a heap of
// its own and pops there. The pop then takes the smallest of three fronts.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/heap/d_ary_heap.hpp>

#include "support/huge_pages.hpp"
#include "support/radix_sort.hpp"

namespace meshswap::swap {

template <typename Face>
class WorstFirstQueue {
 public:
  /// Entry::pushed of a starting face (sorted or revived).
  static constexpr std::uint32_t kStarting = std::numeric_limits<std::uint32_t>::max();
  struct Entry {
    double key;
    Face face;
    std::uint32_t pushed = kStarting;  // a pushed face's place among the pass's pushes (0, 1, 2 ...)
  };
  /// A starting face's place in push order (the caller's numbering, 0, 1, 2 ...), asked for
  /// only to order a revived face against a sorted one of the same block and key.
  using OrderOf = std::function<std::uint32_t(Face)>;

  /// The faces a pass starts with, in push order, each in block_of(face) (< blocks) and keyed
  /// by key_of(face). Precondition: the queue is empty. The list is copied: the caller may free
  /// it once this returns. A caller that holds faces back to revive() later numbers every
  /// starting face (order_of), those held back included.
  template <typename BlockOf, typename KeyOf>
  void start(std::span<const Face> faces, std::uint32_t blocks, BlockOf block_of, KeyOf key_of, OrderOf order_of = {}) {
    place_by_block(faces, blocks, block_of);
    LargeVector<std::pair<double, Face>> scratch;
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::span<std::pair<double, Face>> block(sorted_.data() + first_[b], first_[b + 1] - first_[b]);
      for (auto& [key, face] : block) key = key_of(face);
      sort_by_key(block, scratch);  // stable: equal keys keep push order
    }
    next_ = 0;
    next_block_ = 0;
    order_of_ = std::move(order_of);
    far_ = {};
  }

  /// start() with every face in block 0.
  template <typename KeyOf>
  void start(std::span<const Face> faces, KeyOf key_of, OrderOf order_of = {}) {
    start(faces, 1, [](Face) { return 0u; }, key_of, std::move(order_of));
  }

  bool empty() const { return next_ == sorted_.size() && revived_.empty() && heap_.empty(); }

  /// At most 2^32 - 2 pushes a pass (a face's order is 32 bits, which keeps an entry of the
  /// heap at 24 bytes): far more than a pass over the largest mesh that fits in memory makes.
  void push(std::uint32_t block, double key, Face face) {
    if (pushes_ == kStarting - 1) {
      throw std::length_error("WorstFirstQueue: too many pushes in one pass");
    }
    heap_.push(Ranked::of(block, key, pushes_++, face));
  }
  void push(double key, Face face) { push(0, key, face); }
  /// How many faces this pass pushed: the next push's place among them (Entry::pushed).
  std::uint32_t pushes() const { return pushes_; }

  /// A starting face held back from start(), with the block, key and order it would have had
  /// there. Precondition: still_to_come(block, key, order).
  void revive(std::uint32_t block, double key, std::uint32_t order, Face face) {
    revived_.push(Ranked::of(block, key, order, face));
  }

  /// Whether a starting face of this block, key and order would not have been popped yet: it
  /// lies beyond the farthest place popped. (Pops are not monotone, as a face pushed may take
  /// a place before those popped; the starting faces' are.)
  bool still_to_come(std::uint32_t block, double key, std::uint32_t order) const {
    if (block != far_.block) return block > far_.block;
    if (key != far_.key) return key > far_.key;
    if (far_.pushed) return false;  // starting faces pop first at a tie
    return order > (far_.sorted ? order_of_(far_.face) : far_.order);
  }

  /// Starting faces (sorted or revived) pop before the heap's faces at an equal block and
  /// key: they were pushed first.
  Entry pop() {
    const bool sorted_left = next_ < sorted_.size();
    const bool from_revived = !revived_.empty() && (!sorted_left || revived_first());
    const bool starting = from_revived || sorted_left;
    if (starting && (heap_.empty() || !heap_before_start(from_revived))) {
      if (from_revived) return take(revived_, true);
      const auto& [key, face] = sorted_[next_];
      reach({sorted_block(), key, false, true, 0, face});
      ++next_;
      return {key, face, kStarting};
    }
    return take(heap_, false);
  }

  /// The starting face `ahead` places after the next one to pop from the sorted ones, if
  /// any: what a later pop will likely take (faces pushed or revived meanwhile may come
  /// first). For prefetching.
  const Face* upcoming(std::size_t ahead) const {
    return next_ + ahead < sorted_.size() ? &sorted_[next_ + ahead].second : nullptr;
  }

 private:
  // (block, key, order) packed into one 128-bit number whose order is the triple's, so that
  // the heap compares without a branch:
  //   hi = block (32 bits) | ordered_bits(key) >> 32      lo = ordered_bits(key) << 32 | order
  // order: pushed, push order among the pushed faces; revived, its place in push order. (A
  // key is a quality, never NaN: ordered_bits.)
  struct Ranked {
    std::uint64_t hi, lo;
    Face face;
    static Ranked of(std::uint32_t block, double key, std::uint32_t order, Face face) {
      const std::uint64_t k = ordered_bits(key);
      return {std::uint64_t{block} << 32 | k >> 32, k << 32 | order, face};
    }
    std::uint32_t block() const { return static_cast<std::uint32_t>(hi >> 32); }
    double key() const { return from_ordered_bits(hi << 32 | lo >> 32); }
    std::uint32_t order() const { return static_cast<std::uint32_t>(lo); }
    bool operator<(const Ranked& o) const { return rank() < o.rank(); }

   private:
    __extension__ using Rank = unsigned __int128;
    Rank rank() const { return Rank{hi} << 64 | lo; }
  };
  struct PopsLater {
    bool operator()(const Ranked& a, const Ranked& b) const { return b < a; }
  };
  // A min-heap by rank whose nodes have four children (half a binary heap's depth; a node's
  // children side by side), in huge pages once large. (block, key, order) is a total order
  // (orders differ), so any heap pops in the same sequence.
  using Heap = boost::heap::d_ary_heap<Ranked, boost::heap::arity<4>, boost::heap::compare<PopsLater>,
                                       boost::heap::allocator<HugePageAllocator<Ranked>>>;
  // A place in pop order: (block, key, starting before pushed, order among the starting faces).
  struct Place {
    std::uint32_t block = 0;
    double key = -std::numeric_limits<double>::infinity();
    bool pushed = false, sorted = false;
    std::size_t order = 0;  // a revived face's (a sorted one's is asked for when needed)
    Face face{};
  };
  // At an equal block and key, a pushed place is past a starting one, and a starting one past
  // a starting far_ (starting faces pop in their order).
  void reach(const Place& p) {
    if (p.block != far_.block) {
      if (p.block > far_.block) far_ = p;
      return;
    }
    if (p.key > far_.key || (p.key == far_.key && !far_.pushed)) far_ = p;
  }

  // Counting sort: the faces into sorted_, block after block, each block's in push order
  // (keys still to come); first_[b] is where block b starts, first_[blocks] the end.
  template <typename BlockOf>
  void place_by_block(std::span<const Face> faces, std::uint32_t blocks, BlockOf block_of) {
    if (blocks == 1) {
      first_ = {0, faces.size()};
      sorted_.clear();
      sorted_.reserve(faces.size());
      for (Face f : faces) sorted_.push_back({0, f});
      return;
    }
    first_.assign(std::size_t{blocks} + 1, 0);
    LargeVector<std::uint32_t> block(faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i) ++first_[(block[i] = block_of(faces[i])) + 1];
    for (std::size_t b = 0; b < blocks; ++b) first_[b + 1] += first_[b];
    std::vector<std::size_t> next(first_.begin(), first_.end() - 1);
    sorted_.assign(faces.size(), {});
    for (std::size_t i = 0; i < faces.size(); ++i) sorted_[next[block[i]]++].second = faces[i];
  }

  // The block of sorted_[next_] (next_ < sorted_.size()); next_ only grows, and so does it.
  std::uint32_t sorted_block() {
    while (first_[next_block_ + 1] <= next_) ++next_block_;
    return next_block_;
  }

  bool revived_first() {
    const Ranked& r = revived_.top();
    const std::uint32_t b = sorted_block();
    if (r.block() != b) return r.block() < b;
    const double k = sorted_[next_].first;
    return r.key() < k || (r.key() == k && r.order() < order_of_(sorted_[next_].second));
  }
  // Whether the heap's top comes before the starting front (revived or sorted).
  bool heap_before_start(bool from_revived) {
    const Ranked& h = heap_.top();
    const std::uint32_t b = from_revived ? revived_.top().block() : sorted_block();
    if (h.block() != b) return h.block() < b;
    return h.key() < (from_revived ? revived_.top().key() : sorted_[next_].first);
  }
  Entry take(Heap& heap, bool starting) {
    const Ranked top = heap.top();
    heap.pop();
    const double key = top.key();
    reach({top.block(), key, !starting, false, top.order(), top.face});
    return {key, top.face, starting ? kStarting : top.order()};
  }

  LargeVector<std::pair<double, Face>> sorted_;  // the starting faces, by block then key; popped from next_
  std::vector<std::size_t> first_;               // where each block starts in sorted_, and the end
  std::size_t next_ = 0;
  std::uint32_t next_block_ = 0;  // the block of sorted_[next_], once asked (sorted_block)
  Heap revived_;  // starting faces held back and revived
  Heap heap_;     // pushed later
  std::uint32_t pushes_ = 0;
  OrderOf order_of_;
  Place far_;  // the farthest place popped
};

}  // namespace meshswap::swap
