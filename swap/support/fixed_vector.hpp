#pragma once
// Kept over boost::container::static_vector, on a par in bench_support (within a tenth either
// way, by build): Boost 1.74's has no contiguous iterators, so it is no std::span, which the
// kernels take, and no push_front, which the edge walk uses.
// FixedVector<T, N>: a vector of at most N elements kept inline (no heap), for the kernel's
// per-try scratch (an edge star, a swap's new tets), which is made and dropped ~10^5 times a
// second.
//
// Invariant: elements [0, size) are live; the rest are spares, default-initialized (for the
// kernel's trivial T, handles and points, left unwritten: making one costs nothing for its
// capacity) and never read; a copy copies the live elements only.
#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <span>

namespace meshswap::swap {

template <typename T, std::size_t N>
class FixedVector {
 public:
  FixedVector() = default;
  FixedVector(const FixedVector& other) : size_(other.size_) {
    std::copy_n(other.items_.begin(), other.size_, items_.begin());
  }
  FixedVector& operator=(const FixedVector& other) {
    std::copy_n(other.items_.begin(), other.size_, items_.begin());
    size_ = other.size_;
    return *this;
  }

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
  std::array<T, N> items_;  // not value-initialized: spares are never read
  std::size_t size_ = 0;
};

}  // namespace meshswap::swap
