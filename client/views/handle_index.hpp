#pragma once
// HandleIndex: the place of each IDL handle in a list of them (handle -> Local), for the block
// pattern's copy, which must turn the interfaces' answers (handles) into its own ids many
// thousands of times per pass: a swap::FlatMap, filled once and then only read.
#include <cstdint>
#include <span>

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
    reserve(handles.size());
    for (std::size_t i = 0; i < handles.size(); ++i) insert(handles[i], static_cast<Local>(i));
  }

  /// Room for n entries; forgets what is there (keeping its memory when that is enough).
  void reserve(std::size_t n) { places_.reserve(n); }
  /// Adds h -> place unless h is there already.
  void insert(Id h, Local place) { places_.try_emplace(h, place); }
  /// h's place, or kNoLocal.
  Local find(Id h) const {
    const Local* place = places_.find(h);
    return place ? *place : kNoLocal;
  }

 private:
  swap::FlatMap<Id, Local> places_;
};

}  // namespace meshswap::views
