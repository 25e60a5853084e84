#pragma once
// EntityValues: one value per entity of a view (a vertex, a cell), `absent` until set. When
// the view numbers that kind of entity densely (DenseIndex: entity -> 0, 1, 2 ... of the
// order of the entity count) the values are an array in chunks (DenseChunks); otherwise a
// hash map on the entity (FlatMap).
//
// A dense index may be reused by a new entity once the old one is gone (the native views'
// slots): the owner clears an entity's value when the entity goes, so a new occupant starts
// absent.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "support/flat_map.hpp"
#include "support/huge_pages.hpp"

namespace meshswap::swap {

/// No dense index: a hash map is used. Made from whatever a dense index would be made from.
struct NoDenseIndex {
  NoDenseIndex() = default;
  template <typename Source>
  explicit NoDenseIndex(const Source*) {}
};

/// Values at dense indices 0, 1, 2 ..., `absent` where never set, held in chunks of one huge
/// page each (kHugePage bytes) rather than in one array.
///
/// One array grown by a factor holds up to that factor more than its highest index needs,
/// every slot filled, and for the moment of each growth holds the old array beside the new
/// one: at 10^7 tets the swapper's values alone would hold ~1 GB at its peak, a third of it
/// for nothing. A chunk is never moved, and only the last one is partly filled.
///
/// Invariant: every chunk but the last holds kChunk values; the last holds 1..kChunk values,
/// grown by half at a time as a vector is (a small mesh's values stay small).
template <typename T>
class DenseChunks {
 public:
  explicit DenseChunks(T absent) : absent_(absent) {}

  T get(std::size_t i) const {
    const T* value = find(i);
    return value ? *value : absent_;
  }

  void set(std::size_t i, T value) { slot(i) = value; }

  /// Sets i's value back to absent; an index never set stays so, with nothing allocated.
  void clear(std::size_t i) {
    if (find(i)) slot(i) = absent_;
  }

  /// Asks for i's value to be fetched into the cache ahead of a get (a hint).
  void prefetch(std::size_t i) const {
    if (const T* value = find(i)) __builtin_prefetch(value);
  }

 private:
  static_assert(std::has_single_bit(sizeof(T)) && sizeof(T) <= kHugePage);
  static constexpr std::size_t kChunk = kHugePage / sizeof(T);  // a power of two
  using Chunk = LargeVector<T>;

  // i's value where it is held, or null (beyond the chunks, or beyond the last one's values).
  const T* find(std::size_t i) const {
    const std::size_t c = i / kChunk, at = i % kChunk;
    return c < chunks_.size() && at < chunks_[c].size() ? chunks_[c].data() + at : nullptr;
  }

  T& slot(std::size_t i) {
    const std::size_t c = i / kChunk, at = i % kChunk;
    if (c >= chunks_.size()) {
      chunks_.resize(c + 1);
      for (std::size_t k = 0; k < c; ++k) grow(chunks_[k], kChunk);  // none of them the last now
    }
    Chunk& chunk = chunks_[c];
    if (at >= chunk.size()) grow(chunk, std::min(kChunk, std::max(at + 1, chunk.size() + chunk.size() / 2)));
    return chunk[at];
  }
  // To `size` values (no fewer than it has), allocating exactly that many.
  void grow(Chunk& chunk, std::size_t size) {
    if (chunk.size() >= size) return;
    chunk.reserve(size);
    chunk.resize(size, absent_);
  }

  T absent_;
  std::vector<Chunk> chunks_;
};

template <typename Entity, typename T, typename DenseIndex = NoDenseIndex>
class EntityValues {
 public:
  EntityValues(T absent, DenseIndex index = {}) : absent_(absent), index_(index), dense_(absent) {}

  T get(Entity e) const {
    if constexpr (kDense) {
      return dense_.get(index_(e));
    } else {
      const T* value = hashed_.find(e);
      return value ? *value : absent_;
    }
  }

  void set(Entity e, T value) {
    if constexpr (kDense) {
      dense_.set(index_(e), value);
    } else {
      hashed_[e] = value;
    }
  }

  /// Asks for e's value to be fetched into the cache ahead of a get (a hint); dense only.
  void prefetch(Entity e) const {
    if constexpr (kDense) dense_.prefetch(index_(e));
  }
  void clear(Entity e) {
    if constexpr (kDense) {
      dense_.clear(index_(e));
    } else {
      hashed_.erase(e);
    }
  }

 private:
  static constexpr bool kDense = !std::is_same_v<DenseIndex, NoDenseIndex>;
  T absent_;
  DenseIndex index_;
  DenseChunks<T> dense_;
  FlatMap<Entity, T> hashed_;
};

}  // namespace meshswap::swap
