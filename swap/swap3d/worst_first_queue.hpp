#pragma once
// WorstFirstQueue: faces waiting to be tried, the one next to the worst tet first.
//
// A face is pushed with a key, the worst quality of its tets at that moment. The key of a
// face changes only when a swap replaces one of its tets, and every face of a new tet is
// pushed again with its new key; so an entry whose key no longer matches the face is stale
// (a fresher entry exists, or the face is gone) and is dropped by the caller. Equal keys pop
// in push order, so the order of work depends only on the mesh.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace meshswap::swap {

template <typename Face>
class WorstFirstQueue {
 public:
  struct Entry {
    double key;
    Face face;
  };

  bool empty() const { return heap_.empty(); }

  void push(double key, Face face) {
    heap_.push({key, faces_.size()});
    faces_.push_back(face);
  }

  Entry pop() {
    const auto [key, at] = heap_.top();
    heap_.pop();
    return {key, faces_[at]};
  }

 private:
  using Keyed = std::pair<double, std::size_t>;  // key, push order
  std::priority_queue<Keyed, std::vector<Keyed>, std::greater<Keyed>> heap_;
  std::vector<Face> faces_;
};

}  // namespace meshswap::swap
