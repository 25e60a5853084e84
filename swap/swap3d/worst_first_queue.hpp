#pragma once
// WorstFirstQueue: faces waiting to be tried, the one next to the worst tet first.
//
// A face is pushed with a key, the worst quality of its tets at that moment. The key of a
// face changes only when a swap replaces one of its tets, and every face of a new tet is
// pushed again with its new key; so an entry whose key no longer matches the face is stale
// (a fresher entry exists, or the face is gone) and is dropped by the caller. Equal keys pop
// in push order, so the order of work depends only on the mesh.
//
// A pass starts with every face at once (start()): those are sorted once and popped from the
// front of the array (or start_sorted() is given them sorted, in an array the caller keeps);
// faces pushed later wait in a heap. Each pop takes the smaller of the two
// fronts by (key, push order), a total order, so this pops exactly what one heap would.
// (Every starting face was pushed before every face in the heap.)
//
// A caller may hold some starting faces back, ones it knows would be dropped when popped,
// and revive() any of them later, while its place is still to come: it waits in a heap of
// its own and pops there. The pop then takes the smallest of three fronts.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "support/four_ary_heap.hpp"
#include "support/huge_pages.hpp"
#include "support/radix_sort.hpp"

namespace meshswap::swap {

template <typename Face>
class WorstFirstQueue {
 public:
  struct Entry {
    double key;
    Face face;
  };
  /// A starting face's place in push order (the caller's numbering, 0, 1, 2 ...), asked for
  /// only to order a revived face against a sorted one of equal key.
  using OrderOf = std::function<std::uint32_t(Face)>;

  /// The faces a pass starts with, in push order, each keyed by key_of(face). Precondition:
  /// the queue is empty. The list is taken, and freed once its faces are keyed. A caller
  /// that holds faces back to revive() later numbers every starting face (order_of), those
  /// held back included.
  template <typename KeyOf>
  void start(std::vector<Face> faces, KeyOf key_of, OrderOf order_of = {}) {
    owned_.clear();
    owned_.reserve(faces.size());
    for (Face f : faces) owned_.push_back({key_of(f), f});
    faces = std::vector<Face>();  // frees it ("= {}" would assign an empty list and keep it)
    sort_by_key(owned_);  // stable: equal keys keep push order
    start_sorted(owned_, std::move(order_of));
  }

  /// As start(), with the starting faces and their keys already sorted by (key, push order),
  /// in an array that outlives the pass. Precondition: the queue is empty.
  void start_sorted(std::span<const std::pair<double, Face>> sorted, OrderOf order_of = {}) {
    sorted_ = sorted;
    next_ = 0;
    order_of_ = std::move(order_of);
    far_ = {};
  }

  bool empty() const { return next_ == sorted_.size() && revived_.empty() && heap_.empty(); }

  void push(double key, Face face) { heap_.push({key, pushes_++, face}); }

  /// A starting face held back from start(), with the key and order it would have had
  /// there. Precondition: still_to_come(key, order).
  void revive(double key, std::uint32_t order, Face face) { revived_.push({key, order, face}); }

  /// Whether a starting face of this key and order would not have been popped yet: it lies
  /// beyond the farthest place popped. (Pops are not monotone, as a face pushed may take a
  /// key below those popped; the starting faces' are.)
  bool still_to_come(double key, std::uint32_t order) const {
    if (key != far_.key) return key > far_.key;
    if (far_.pushed) return false;  // starting faces pop first at a tie
    return order > (far_.sorted ? order_of_(far_.face) : far_.order);
  }

  /// Starting faces (sorted or revived) pop before the heap's faces at an equal key: they
  /// were pushed first.
  Entry pop() {
    const bool sorted_left = next_ < sorted_.size();
    const bool from_revived = !revived_.empty() && (!sorted_left || revived_first());
    const bool starting = from_revived || sorted_left;
    const double start_key = from_revived ? revived_.top().key : sorted_left ? sorted_[next_].first : 0;
    if (starting && (heap_.empty() || !(heap_.top().key < start_key))) {
      if (from_revived) return take(revived_, true);
      const auto& [key, face] = sorted_[next_++];
      reach({key, false, true, 0, face});
      return {key, face};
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
  struct Ranked {
    double key;
    std::size_t order;  // pushed: push order among the pushed faces; revived: place in push order
    Face face;
    bool operator<(const Ranked& o) const { return key < o.key || (key == o.key && order < o.order); }
  };
  // (key, order) is a total order (orders differ), so any heap pops in the same sequence.
  using Heap = FourAryHeap<Ranked>;
  // A place in pop order: (key, starting before pushed, order among the starting faces).
  struct Place {
    double key = -std::numeric_limits<double>::infinity();
    bool pushed = false, sorted = false;
    std::size_t order = 0;  // a revived face's (a sorted one's is asked for when needed)
    Face face{};
  };
  // At an equal key, a pushed place is past a starting one, and a starting one past a
  // starting far_ (starting faces pop in their order).
  void reach(const Place& p) {
    if (p.key > far_.key || (p.key == far_.key && !far_.pushed)) far_ = p;
  }

  bool revived_first() const {
    const Ranked& r = revived_.top();
    const double k = sorted_[next_].first;
    return r.key < k || (r.key == k && r.order < order_of_(sorted_[next_].second));
  }
  Entry take(Heap& heap, bool starting) {
    const Ranked top = heap.top();
    heap.pop();
    reach({top.key, !starting, false, top.order, top.face});
    return {top.key, top.face};
  }

  LargeVector<std::pair<double, Face>> owned_;   // start()'s sorted starting faces
  std::span<const std::pair<double, Face>> sorted_;  // the starting faces, sorted; popped from next_
  std::size_t next_ = 0;
  Heap revived_;  // starting faces held back and revived
  Heap heap_;     // pushed later
  std::size_t pushes_ = 0;
  OrderOf order_of_;
  Place far_;  // the farthest place popped
};

}  // namespace meshswap::swap
