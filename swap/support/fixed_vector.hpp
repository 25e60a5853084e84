#pragma once
// FixedVector<T, N>: a vector of at most N elements kept inline (no heap), for the kernel's
// per-try scratch (an edge star, a swap's new tets), which is made and dropped ~10^5 times a
// second. Invariant: elements [0, size) are live; the rest are default-constructed spares,
// so T must be default-constructible and cheap to copy (handles, points).
#include <array>
#include <cassert>
#include <cstddef>
#include <span>

namespace meshswap::swap {

template <typename T, std::size_t N>
class FixedVector {
 public:
  static constexpr std::size_t capacity() { return N; }
  std::size_t size() const { return size_; }

  void push_back(const T& x) {
    assert(size_ < N);
    items_[size_++] = x;
  }
  /// Puts x first, moving the others up one place.
  void push_front(const T& x) {
    assert(size_ < N);
    for (std::size_t i = size_; i > 0; --i) items_[i] = items_[i - 1];
    items_[0] = x;
    ++size_;
  }

  T& operator[](std::size_t i) {
    assert(i < size_);
    return items_[i];
  }
  const T& operator[](std::size_t i) const {
    assert(i < size_);
    return items_[i];
  }
  T& front() { return (*this)[0]; }
  const T& front() const { return (*this)[0]; }
  T& back() { return (*this)[size_ - 1]; }
  const T& back() const { return (*this)[size_ - 1]; }

  T* begin() { return items_.data(); }
  T* end() { return items_.data() + size_; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + size_; }

  operator std::span<const T>() const { return {items_.data(), size_}; }

 private:
  std::array<T, N> items_{};
  std::size_t size_ = 0;
};

}  // namespace meshswap::swap
