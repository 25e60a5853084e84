#pragma once
// FacetIndex: finds a facet by its vertices, whatever their order — the cheap duplicate check
// behind "create a facet that already exists → the existing one, ALREADY_EXISTED".
//
// Open addressing with linear probing over a power-of-two table. Keys are the sorted vertex
// slots (a 2D edge leaves the third slot kNoVertex). Erased entries become tombstones, which
// lookups probe past and inserts reuse; the table is rebuilt when live + tombstones exceed
// 3/4 of its capacity, at twice its live count (so at most half full again).
#include <algorithm>
#include <utility>
#include <array>
#include <cstdint>
#include <vector>

#include "support/huge_pages.hpp"

namespace meshswap::db {

class FacetIndex {
 public:
  static constexpr std::uint32_t kNoVertex = 0xffffffffu;
  static constexpr std::uint32_t kNotFound = 0xffffffffu;
  using Key = std::array<std::uint32_t, 3>;

  /// The key of a facet with these vertex slots (2 or 3 of them).
  static Key key_of(const std::uint32_t* vertices, int count) {
    Key k{vertices[0], vertices[1], count == 3 ? vertices[2] : kNoVertex};
    // A three-comparator sorting network (kNoVertex is the largest value, so 2D keys sort too).
    if (k[0] > k[1]) std::swap(k[0], k[1]);
    if (k[1] > k[2]) std::swap(k[1], k[2]);
    if (k[0] > k[1]) std::swap(k[0], k[1]);
    return k;
  }

  /// Key equality, compared inline and with one branch (std::array's == calls memcmp, and
  /// three short-circuit tests mispredict: most comparisons in a short list fail).
  static bool same_key(const Key& a, const Key& b) {
    return ((a[0] ^ b[0]) | (a[1] ^ b[1]) | (a[2] ^ b[2])) == 0;
  }

  std::uint32_t find(const Key& key) const;
  /// Asks for the key's first probe to be fetched into the cache ahead of a find or insert
  /// (a hint: a loop over many keys in no order of the table's waits on each otherwise).
  void prefetch(const Key& key) const {
    if (!table_.empty()) __builtin_prefetch(&table_[probe_start(key)]);
  }
  /// Precondition: key is not present.
  void insert(const Key& key, std::uint32_t facet);
  /// Precondition: key is present.
  void erase(const Key& key);
  std::uint32_t size() const { return live_; }
  /// The entries its memory holds (the table's size, a power of two; 0 once cleared).
  std::size_t capacity() const { return table_.capacity(); }
  void reserve(std::size_t facets);
  /// Empties the index and frees its table.
  void clear();

 private:
  struct Entry {
    Key key;
    std::uint32_t facet;  // kNotFound: empty; kTombstone: erased
  };
  static constexpr std::uint32_t kTombstone = 0xfffffffeu;

  static std::uint64_t hash(const Key& k);
  std::size_t probe_start(const Key& k) const { return hash(k) & (table_.size() - 1); }
  void rebuild(std::size_t capacity);

  swap::LargeVector<Entry> table_;
  std::uint32_t live_ = 0;
  std::uint32_t tombstones_ = 0;
};

}  // namespace meshswap::db
