#pragma once
// Kept over kj::HashMap: bench_support fills, reads and erases 2^20 handles in 273 ms against 359
// (std::unordered_map 1256), and reads an index in a swap's order in 137 ms against 242.
// FlatMap<Key, V>: a hash map for entity handles (integers, or anything std::hash takes), for
// the memories of a mesh that look handles up many times per swap (the kernels' per-entity
// values on views with no dense numbering; the IDL views' mirrors): open addressing with
// linear probing in one array (a lookup is one hash and, mostly, one cache line), erasure by
// moving back the entries after the hole (no tombstones).
//
// Invariants: the table's size is a power of two, at least twice the entries, so every probe
// sequence ends at an empty slot; an entry lies between its home slot and the first empty
// slot after it (cyclically). A pointer from find() is valid until the next insertion or
// erasure.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace meshswap::swap {

template <typename Key, typename V>
class FlatMap {
 public:
  std::size_t size() const { return size_; }

  /// Room for n entries without growing; forgets what is there (keeping the table's memory
  /// when it is large enough).
  void reserve(std::size_t n) {
    slots_.assign(std::bit_ceil(2 * n + 2), Slot{});
    size_ = 0;
    shift_ = 64 - std::countr_zero(slots_.size());
  }

  V* find(const Key& key) {
    const std::size_t s = slot_of(key);
    return s == kNotThere ? nullptr : &slots_[s].value;
  }
  const V* find(const Key& key) const {
    const std::size_t s = slot_of(key);
    return s == kNotThere ? nullptr : &slots_[s].value;
  }
  bool contains(const Key& key) const { return find(key) != nullptr; }

  /// key's value, inserted as V{} if it was not there.
  V& operator[](const Key& key) { return *try_emplace(key, V{}).first; }
  /// Inserts key -> value unless key is there; the value there, and whether it was inserted.
  std::pair<V*, bool> try_emplace(const Key& key, const V& value) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t s = home(key);
    for (; slots_[s].used; s = next(s)) {
      if (slots_[s].key == key) return {&slots_[s].value, false};
    }
    slots_[s] = {key, value, true};
    ++size_;
    return {&slots_[s].value, true};
  }

  void erase(const Key& key) {
    std::size_t hole = slot_of(key);
    if (hole == kNotThere) return;
    // Move back each later entry of the run whose home does not lie after the hole.
    for (std::size_t s = next(hole); slots_[s].used; s = next(s)) {
      const std::size_t want = home(slots_[s].key);
      const bool reachable_from_hole = ((s - want) & mask()) >= ((s - hole) & mask());
      if (reachable_from_hole) {
        slots_[hole] = std::move(slots_[s]);
        hole = s;
      }
    }
    slots_[hole] = Slot{};
    --size_;
  }

 private:
  struct Slot {
    Key key{};
    V value{};
    bool used = false;
  };
  static constexpr std::size_t kNotThere = ~std::size_t{0};
  /// key's slot, or kNotThere.
  std::size_t slot_of(const Key& key) const {
    if (slots_.empty()) return kNotThere;
    for (std::size_t s = home(key);; s = next(s)) {
      if (!slots_[s].used) return kNotThere;
      if (slots_[s].key == key) return s;
    }
  }
  std::size_t mask() const { return slots_.size() - 1; }
  std::size_t next(std::size_t s) const { return (s + 1) & mask(); }
  // Fibonacci hashing (the product's top bits) of std::hash (for integers, the identity):
  // handles may differ only in their high or their low bits.
  std::size_t home(const Key& key) const {
    const std::uint64_t h = std::hash<Key>{}(key);
    return static_cast<std::size_t>(((h ^ (h >> 32)) * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  // Called when the table is half full: reserve(entries) doubles it (a quarter full again).
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    reserve(std::max<std::size_t>(size_, 8));
    for (Slot& slot : old) {
      if (slot.used) try_emplace(slot.key, slot.value);
    }
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  int shift_ = 63;
};

}  // namespace meshswap::swap
