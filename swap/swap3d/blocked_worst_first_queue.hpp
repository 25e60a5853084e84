#pragma once
// BlockedWorstFirstQueue: the worst-first queue of a mesh cut into spatial blocks. Every face
// belongs to one block (block_grid.hpp: where its vertices lie); faces pop by (block, key,
// push order), so one block is worked on worst first until nothing is left in it, then the
// next. A swap near a block's edge may push a face of a block already done (it pops at once,
// lowest block first) or of one to come (it waits for its block).
//
// Why: worst first over a whole large mesh is no order in memory. At millions of tets each try
// waits for memory; within a block of ~10^5 tets what it reads stays in the cache. With one
// block it is WorstFirstQueue exactly.
//
// One WorstFirstQueue per block; (block, key, order) is a total order, and so is each
// queue's (key, order), so this pops exactly what one queue keyed by (block, key) would. The
// farthest place popped is in the highest block popped from (its queue's own farthest place):
// a face of a lower block is behind it, a face of a higher one still to come.
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "support/huge_pages.hpp"
#include "support/radix_sort.hpp"
#include "swap3d/worst_first_queue.hpp"

namespace meshswap::swap {

template <typename Face>
class BlockedWorstFirstQueue {
 public:
  using Queue = WorstFirstQueue<Face>;
  using Entry = typename Queue::Entry;
  using OrderOf = typename Queue::OrderOf;

  explicit BlockedWorstFirstQueue(std::size_t blocks) : queues_(blocks) {}

  std::size_t blocks() const { return queues_.size(); }

  /// WorstFirstQueue::start, each face into the queue of block_of(face), keeping push order
  /// within each block. Precondition: the queue is empty.
  template <typename BlockOf, typename KeyOf>
  void start(std::vector<Face> faces, BlockOf block_of, KeyOf key_of, OrderOf order_of = {}) {
    lowest_ = 0;
    highest_popped_ = 0;
    if (queues_.size() == 1) return queues_[0].start(std::move(faces), key_of, std::move(order_of));
    const std::vector<std::size_t> first = place_by_block(std::move(faces), block_of);
    LargeVector<std::pair<double, Face>> scratch;
    for (std::size_t b = 0; b < queues_.size(); ++b) {
      const std::span<std::pair<double, Face>> block(sorted_.data() + first[b], first[b + 1] - first[b]);
      for (auto& [key, face] : block) key = key_of(face);
      sort_by_key(block, scratch);  // stable: equal keys keep push order
      queues_[b].start_sorted(block, order_of);
    }
  }

  bool empty() {
    settle();
    return lowest_ == queues_.size();
  }

  void push(std::uint32_t block, double key, Face face) {
    queues_[block].push(key, face);
    lower_to(block);
  }

  /// WorstFirstQueue::revive, in the face's block. Precondition: still_to_come(block, key, order).
  void revive(std::uint32_t block, double key, std::uint32_t order, Face face) {
    queues_[block].revive(key, order, face);
    lower_to(block);
  }

  /// Whether a starting face of this block, key and order would not have been popped yet.
  bool still_to_come(std::uint32_t block, double key, std::uint32_t order) const {
    if (block != highest_popped_) return block > highest_popped_;
    return queues_[block].still_to_come(key, order);
  }

  /// Precondition: !empty().
  Entry pop() {
    settle();
    if (lowest_ > highest_popped_) highest_popped_ = lowest_;
    return queues_[lowest_].pop();
  }

  /// WorstFirstQueue::upcoming, in the block that pops next (for prefetching).
  const Face* upcoming(std::size_t ahead) const {
    return lowest_ < queues_.size() ? queues_[lowest_].upcoming(ahead) : nullptr;
  }

 private:
  void lower_to(std::size_t block) {
    if (block < lowest_) lowest_ = block;
  }
  // Invariant after settle(): every block below lowest_ is empty, and lowest_ is not (or is
  // the number of blocks).
  void settle() {
    while (lowest_ < queues_.size() && queues_[lowest_].empty()) ++lowest_;
  }

  // Counting sort: the faces into sorted_, block after block, each block's in push order
  // (keys still to come). Returns where each block starts, and the end.
  template <typename BlockOf>
  std::vector<std::size_t> place_by_block(std::vector<Face> faces, BlockOf block_of) {
    std::vector<std::size_t> first(queues_.size() + 1, 0);
    std::vector<std::uint32_t> block(faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i) ++first[(block[i] = block_of(faces[i])) + 1];
    for (std::size_t b = 0; b < queues_.size(); ++b) first[b + 1] += first[b];
    std::vector<std::size_t> next(first.begin(), first.end() - 1);
    sorted_.assign(faces.size(), {});
    for (std::size_t i = 0; i < faces.size(); ++i) sorted_[next[block[i]]++].second = faces[i];
    return first;
  }

  std::vector<Queue> queues_;
  LargeVector<std::pair<double, Face>> sorted_;  // every block's starting faces, block after block
  std::size_t lowest_ = 0;           // no block below it holds a face
  std::size_t highest_popped_ = 0;  // the block of the farthest place popped
};

}  // namespace meshswap::swap
