#pragma once
// HandleIndex: the place of each IDL handle in a list of them (handle -> Local), for the block
// pattern's copy, which must turn the interfaces' answers (handles) into its own ids many
// thousands of times per pass. An open-addressing table with linear probing, filled once and
// then only read: two words a slot, no allocation per entry.
//
// Invariant: the table's size is a power of two and at least twice the entries, so every
// probe sequence ends at an empty slot (value kNoLocal).
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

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
  void reserve(std::size_t n) {
    slots_.assign(std::bit_ceil(2 * n + 2), Slot{0, kNoLocal});
    mask_ = slots_.size() - 1;
    shift_ = 64 - std::countr_zero(slots_.size());
  }
  /// Adds h -> place unless h is there already (within the reserved count).
  void insert(Id h, Local place) {
    std::size_t s = home(h);
    while (slots_[s].place != kNoLocal) {
      if (slots_[s].handle == h) return;
      s = (s + 1) & mask_;
    }
    slots_[s] = {h, place};
  }
  /// h's place, or kNoLocal.
  Local find(Id h) const {
    if (slots_.empty()) return kNoLocal;
    for (std::size_t s = home(h);; s = (s + 1) & mask_) {
      if (slots_[s].place == kNoLocal || slots_[s].handle == h) return slots_[s].place;
    }
  }

 private:
  struct Slot {
    Id handle;
    Local place;  // kNoLocal: empty
  };
  // Fibonacci hashing (the product's top bits): handles are opaque, and may differ only in
  // their high or their low bits.
  std::size_t home(Id h) const { return static_cast<std::size_t>(((h ^ (h >> 32)) * 0x9E3779B97F4A7C15ull) >> shift_); }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  int shift_ = 63;
};

}  // namespace meshswap::views
