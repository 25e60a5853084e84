#pragma once
// SortedTags: a file's node tags, put in increasing order once and then looked up (internal
// to io/). A tag's place is a subtraction where the tags are dense (t0, t0 + 1, ...: how gmsh
// and we number them), a binary search otherwise.
#include <algorithm>
#include <cstddef>
#include <optional>

#include "support/huge_pages.hpp"

namespace meshswap::io::detail {

template <class Tag>
class SortedTags {
 public:
  void clear() { tags_.clear(), dense_ = false; }
  void reserve(std::size_t n) { tags_.reserve(n); }
  void push_back(Tag tag) { tags_.push_back(tag); }
  const swap::LargeVector<Tag>& tags() const { return tags_; }

  /// Puts the tags in order (a sorted list is left as it is) and notes whether they are
  /// dense; before any place().
  void seal() {
    if (!std::is_sorted(tags_.begin(), tags_.end())) std::sort(tags_.begin(), tags_.end());
    dense_ = !tags_.empty() && static_cast<std::size_t>(tags_.back() - tags_.front()) == tags_.size() - 1 &&
             std::adjacent_find(tags_.begin(), tags_.end()) == tags_.end();
  }

  /// The place of `tag` in the order (its first, if it is there twice), or nullopt.
  std::optional<std::size_t> place(Tag tag) const {
    if (dense_) {
      if (tag < tags_.front() || tag > tags_.back()) return std::nullopt;
      return static_cast<std::size_t>(tag - tags_.front());
    }
    const auto it = std::lower_bound(tags_.begin(), tags_.end(), tag);
    if (it == tags_.end() || *it != tag) return std::nullopt;
    return static_cast<std::size_t>(it - tags_.begin());
  }

 private:
  swap::LargeVector<Tag> tags_;
  bool dense_ = false;
};

}  // namespace meshswap::io::detail
