#pragma once
// EntityValues: one value per entity of a view (a vertex, a cell), `absent` until set. When
// the view numbers that kind of entity densely (DenseIndex: entity -> 0, 1, 2 ... of the
// order of the entity count) the values are an array; otherwise a hash map on the entity
// (FlatMap).
//
// A dense index may be reused by a new entity once the old one is gone (the native views'
// slots): the owner clears an entity's value when the entity goes, so a new occupant starts
// absent.
#include <algorithm>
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

template <typename Entity, typename T, typename DenseIndex = NoDenseIndex>
class EntityValues {
 public:
  EntityValues(T absent, DenseIndex index = {}) : absent_(absent), index_(index) {}

  T get(Entity e) const {
    if constexpr (kDense) {
      const std::size_t i = index_(e);
      return i < dense_.size() ? dense_[i] : absent_;
    } else {
      const T* value = hashed_.find(e);
      return value ? *value : absent_;
    }
  }

  void set(Entity e, T value) {
    if constexpr (kDense) {
      const std::size_t i = index_(e);
      if (i >= dense_.size()) dense_.resize(std::max(i + 1, dense_.size() + dense_.size() / 2), absent_);
      dense_[i] = value;
    } else {
      hashed_[e] = value;
    }
  }

  /// Asks for e's value to be fetched into the cache ahead of a get (a hint); dense only.
  void prefetch(Entity e) const {
    if constexpr (kDense) {
      if (const std::size_t i = index_(e); i < dense_.size()) __builtin_prefetch(&dense_[i]);
    }
  }
  void clear(Entity e) {
    if constexpr (kDense) {
      set(e, absent_);
    } else {
      hashed_.erase(e);
    }
  }

 private:
  static constexpr bool kDense = !std::is_same_v<DenseIndex, NoDenseIndex>;
  T absent_;
  DenseIndex index_;
  LargeVector<T> dense_;
  FlatMap<Entity, T> hashed_;
};

}  // namespace meshswap::swap
