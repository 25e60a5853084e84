#pragma once
// FourAryHeap: a min-heap (by T's operator<) whose nodes have four children. Half the depth
// of a binary heap, so a pop reads half as many levels; a node's four children lie side by
// side, so each level is one or two cache lines. std::priority_queue's interface, reduced to
// what the worst-first queue uses.
//
// Invariant: no item is less than its parent, item (i - 1) / 4; so items_[0] is a least one.
#include <cstddef>

#include "support/huge_pages.hpp"

namespace meshswap::swap {

template <typename T>
class FourAryHeap {
 public:
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const T& top() const { return items_.front(); }

  void push(const T& item) {
    std::size_t i = items_.size();
    items_.push_back(item);
    while (i > 0) {  // move the hole up past every parent the item is less than
      const std::size_t parent = (i - 1) / kArity;
      if (!(item < items_[parent])) break;
      items_[i] = items_[parent];
      i = parent;
    }
    items_[i] = item;
  }

  void pop() {
    const T last = items_.back();
    items_.pop_back();
    const std::size_t n = items_.size();
    if (n == 0) return;
    std::size_t i = 0;
    for (;;) {  // move the hole down to where the last item is no greater than the children
      const std::size_t first = kArity * i + 1;
      if (first >= n) break;
      const std::size_t end = first + kArity < n ? first + kArity : n;
      std::size_t least = first;
      for (std::size_t c = first + 1; c < end; ++c) {
        if (items_[c] < items_[least]) least = c;
      }
      if (!(items_[least] < last)) break;
      items_[i] = items_[least];
      i = least;
    }
    items_[i] = last;
  }

 private:
  static constexpr std::size_t kArity = 4;
  LargeVector<T> items_;
};

}  // namespace meshswap::swap
