#include "db/facet_index.hpp"

#include <cassert>

namespace meshswap::db {

std::uint64_t FacetIndex::hash(const Key& k) {
  // Mix each 32-bit slot with a distinct odd multiplier, then fold the high bits down.
  std::uint64_t h = k[0] * 0x9E3779B97F4A7C15ull;
  h ^= (k[1] + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
  h ^= (k[2] + 0x85EBCA77C2B2AE63ull) * 0x165667B19E3779F9ull;
  return h ^ (h >> 29);
}

std::uint32_t FacetIndex::find(const Key& key) const {
  if (table_.empty()) return kNotFound;
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = probe_start(key);; i = (i + 1) & mask) {
    const Entry& e = table_[i];
    if (e.facet == kNotFound) return kNotFound;
    if (e.facet != kTombstone && same_key(e.key, key)) return e.facet;
  }
}

void FacetIndex::insert(const Key& key, std::uint32_t facet) {
  assert(facet < kTombstone);
  // Full (live + tombstones > 3/4): rebuilt at twice the live count, so at most half full
  // again. A table full of tombstones is rebuilt at the same size: it grows only with its
  // live facets.
  if (4 * (std::size_t{live_} + tombstones_ + 1) > 3 * table_.size()) {
    rebuild(std::max<std::size_t>(64, 2 * (std::size_t{live_} + 1)));
  }
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = probe_start(key);; i = (i + 1) & mask) {
    Entry& e = table_[i];
    if (e.facet == kNotFound || e.facet == kTombstone) {
      if (e.facet == kTombstone) --tombstones_;
      e = {key, facet};
      ++live_;
      return;
    }
    assert(!same_key(e.key, key));
  }
}

void FacetIndex::erase(const Key& key) {
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = probe_start(key);; i = (i + 1) & mask) {
    Entry& e = table_[i];
    assert(e.facet != kNotFound);
    if (e.facet != kTombstone && same_key(e.key, key)) {
      e.facet = kTombstone;
      --live_;
      ++tombstones_;
      return;
    }
  }
}

void FacetIndex::clear() {
  table_ = decltype(table_)();  // frees it ("= {}" would assign an empty list and keep it)
  live_ = 0;
  tombstones_ = 0;
}

void FacetIndex::reserve(std::size_t facets) {
  if (4 * facets > 3 * table_.size()) rebuild(2 * facets);
}

void FacetIndex::rebuild(std::size_t capacity) {
  std::size_t size = 64;
  while (size < capacity) size *= 2;
  swap::LargeVector<Entry> old = std::move(table_);
  table_.assign(size, Entry{{}, kNotFound});
  live_ = tombstones_ = 0;
  for (const Entry& e : old) {
    if (e.facet != kNotFound && e.facet != kTombstone) insert(e.key, e.facet);
  }
}

}  // namespace meshswap::db
