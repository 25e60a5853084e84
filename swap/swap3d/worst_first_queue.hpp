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
  /// the queue is empty. The faces are kept, not copied: a pass's largest arrays are these.
  template <typename KeyOf>
  void start(std::vector<Face> faces, KeyOf key_of) {
    faces_ = std::move(faces);
    next_ = 0;
    sorted_.clear();
    sorted_.reserve(faces_.size());
    for (std::size_t i = 0; i < faces_.size(); ++i) sorted_.push_back({key_of(faces_[i]), i});
    sort_by_key(sorted_);  // push order rises along sorted_: the order of (key, push order)
  }

  bool empty() const { return next_ == sorted_.size() && heap_.empty(); }

  void push(double key, Face face) {
    heap_.push({key, faces_.size()});
    faces_.push_back(face);
  }

  Entry pop() {
    Keyed top;
    if (heap_.empty() || (next_ < sorted_.size() && sorted_[next_] < heap_.top())) {
      top = sorted_[next_++];
    } else {
      top = heap_.top();
      heap_.pop();
    }
    return {top.first, faces_[top.second]};
  }

 private:
  using Keyed = std::pair<double, std::size_t>;  // key, push order
  std::vector<Keyed> sorted_;                      // the starting faces, sorted; popped from next_
  std::size_t next_ = 0;
  std::priority_queue<Keyed, std::vector<Keyed>, std::greater<Keyed>> heap_;  // pushed later
  std::vector<Face> faces_;
};

}  // namespace meshswap::swap
