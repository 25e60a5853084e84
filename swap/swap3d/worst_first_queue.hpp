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
// front of the array; faces pushed later wait in a heap. Each pop takes the smaller of the two
// fronts by (key, push order), a total order, so this pops exactly what one heap would.
// (Every starting face was pushed before every face in the heap.)
#include <algorithm>
#include <cstddef>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "support/radix_sort.hpp"

namespace meshswap::swap {

template <typename Face>
class WorstFirstQueue {
 public:
  struct Entry {
    double key;
    Face face;
  };

  /// The faces a pass starts with, in push order, each keyed by key_of(face). Precondition:
  /// the queue is empty. The list is taken, and freed once its faces are keyed.
  template <typename KeyOf>
  void start(std::vector<Face> faces, KeyOf key_of) {
    next_ = 0;
    sorted_.clear();
    sorted_.reserve(faces.size());
    for (Face f : faces) sorted_.push_back({key_of(f), f});
    faces = {};
    sort_by_key(sorted_);  // stable: equal keys keep push order
  }

  bool empty() const { return next_ == sorted_.size() && heap_.empty(); }

  void push(double key, Face face) { heap_.push({key, pushes_++, face}); }

  /// A starting face pushes the heap's faces at an equal key: it was pushed first.
  Entry pop() {
    if (heap_.empty() || (next_ < sorted_.size() && !(heap_.top().key < sorted_[next_].first))) {
      const auto& [key, face] = sorted_[next_++];
      return {key, face};
    }
    const Pushed top = heap_.top();
    heap_.pop();
    return {top.key, top.face};
  }

  /// The starting face `ahead` places after the next one to pop from them, if any: what a
  /// later pop will likely take (faces pushed meanwhile may come first). For prefetching.
  const Face* upcoming(std::size_t ahead) const {
    return next_ + ahead < sorted_.size() ? &sorted_[next_ + ahead].second : nullptr;
  }

 private:
  struct Pushed {
    double key;
    std::size_t order;  // push order among the pushed faces
    Face face;
    bool operator>(const Pushed& o) const { return key > o.key || (key == o.key && order > o.order); }
  };
  std::vector<std::pair<double, Face>> sorted_;  // the starting faces, sorted; popped from next_
  std::size_t next_ = 0;
  std::priority_queue<Pushed, std::vector<Pushed>, std::greater<Pushed>> heap_;  // pushed later
  std::size_t pushes_ = 0;
};

}  // namespace meshswap::swap
