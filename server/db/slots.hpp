#pragma once
// SlotAllocator: the bookkeeping behind stable handles for one kind of entity. Slots are
// dense indices into the kind's arrays; a deleted slot goes on a free list and is reused
// (last freed, first reused) with its generation advanced.
//
// Invariant: live(i) == (i < generation.size() && alive[i]); the free list holds exactly the
// dead slots, each once.
#include <cstdint>
#include <vector>

#include "db/handle.hpp"

namespace meshswap::db {

class SlotAllocator {
 public:
  explicit SlotAllocator(EntityType kind) : kind_(kind) {}

  /// A free slot (reused or new). The caller grows its own arrays to size() if needed.
  std::uint32_t allocate() {
    ++live_count_;
    if (!free_.empty()) {
      const std::uint32_t slot = free_.back();
      free_.pop_back();
      alive_[slot] = 1;
      return slot;
    }
    generation_.push_back(1);
    alive_.push_back(1);
    return static_cast<std::uint32_t>(generation_.size() - 1);
  }

  void release(std::uint32_t slot) {
    alive_[slot] = 0;
    std::uint32_t next = (generation_[slot] + 1) & Handle::kGenerationMask;
    generation_[slot] = next == 0 ? 1 : next;
    free_.push_back(slot);
    --live_count_;
  }

  bool live(std::uint32_t slot) const { return slot < alive_.size() && alive_[slot]; }
  bool live(Handle h) const {
    return h.kind() == kind_ && live(h.index()) && generation_[h.index()] == h.generation();
  }
  /// Asks for what live(slot) reads to be fetched into the cache (a hint: it reads nothing).
  void prefetch(std::uint32_t slot) const {
    __builtin_prefetch(generation_.data() + slot);
    __builtin_prefetch(alive_.data() + slot);
  }
  Handle handle(std::uint32_t slot) const { return Handle::make(kind_, generation_[slot], slot); }

  std::uint32_t size() const { return static_cast<std::uint32_t>(alive_.size()); }
  std::uint32_t live_count() const { return live_count_; }
  EntityType kind() const { return kind_; }

 private:
  EntityType kind_;
  std::vector<std::uint32_t> generation_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::uint32_t> free_;
  std::uint32_t live_count_ = 0;
};

}  // namespace meshswap::db
