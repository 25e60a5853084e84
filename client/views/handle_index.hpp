#pragma once
// HandleIndex: the place of each IDL handle in a list of them (handle -> Local), for the block
// pattern's copy, which must turn the interfaces' answers (handles) into its own ids many
// thousands of times per pass: filled once and then only read. Handles that fill most of
// the range between the least and the greatest (as a database's slot numbers with equal
// kind and generation bits do, before any slot is reused) go in a table over that range, a
// lookup one subtraction and one read; others in a swap::FlatMap.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "support/flat_map.hpp"
#include "views/api_mesh.hpp"

namespace meshswap::views {

using Local = std::uint32_t;
inline constexpr Local kNoLocal = 0xffffffffu;

class HandleIndex {
 public:
  HandleIndex() = default;
  /// handles[i] -> i; a handle listed twice keeps its first place.
  explicit HandleIndex(std::span<const Id> handles) {
    if (fill_range_table(handles)) return;
    reserve(handles.size());
    for (std::size_t i = 0; i < handles.size(); ++i) insert(handles[i], static_cast<Local>(i));
  }

  /// Room for n entries in the map; forgets what is there (keeping its memory when that is
  /// enough), the range table too.
  void reserve(std::size_t n) {
    range_.clear();
    places_.reserve(n);
  }
  /// Adds h -> place unless h is there already. Precondition: no range table (an index made
  /// empty, or reserve() since).
  void insert(Id h, Local place) { places_.try_emplace(h, place); }
  /// h's place, or kNoLocal.
  Local find(Id h) const {
    if (!range_.empty()) {
      const Id at = h - least_;  // below least_: wraps past the table's end
      return at < range_.size() ? range_[at] : kNoLocal;
    }
    const Local* place = places_.find(h);
    return place ? *place : kNoLocal;
  }
  /// Whether the handles went in a range table (for the tests).
  bool looks_up_by_range() const { return !range_.empty(); }

 private:
  /// A range table at most this many times as long as the list.
  static constexpr std::size_t kMostRangePerHandle = 4;

  bool fill_range_table(std::span<const Id> handles) {
    if (handles.empty()) return false;
    const auto [least, greatest] = std::minmax_element(handles.begin(), handles.end());
    const Id width = *greatest - *least;
    if (width >= kMostRangePerHandle * handles.size()) return false;
    least_ = *least;
    range_.assign(width + 1, kNoLocal);
    for (std::size_t i = 0; i < handles.size(); ++i) {
      Local& place = range_[handles[i] - least_];
      if (place == kNoLocal) place = static_cast<Local>(i);
    }
    return true;
  }

  std::vector<Local> range_;  // range_[h - least_]: h's place (kNoLocal: not listed); empty: the map
  Id least_ = 0;
  swap::FlatMap<Id, Local> places_;
};

}  // namespace meshswap::views
