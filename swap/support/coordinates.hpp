#pragma once
// Coordinates: a mesh's x,y,z per vertex, either owned (a LargeVector, on huge pages once
// large) or borrowed from a caller's array (a numpy array handed to the Python module).
//
// Invariants:
//   - data() and size() always describe the coordinates in use: the borrowed array while
//     borrowed, the owned vector otherwise (data_ and size_ are refreshed after every change
//     to the owned vector, so a read costs no branch).
//   - Borrowed coordinates are never written: every mutable access (a non-const operator[],
//     begin/end, push_back, insert, resize, ...) first copies them into the owned vector,
//     and from then on they are owned. A reserve to no more than the borrowed size, or a
//     resize to it, changes nothing and copies nothing.
//   - The lender keeps the array alive and unchanged while anything borrows it; a copy of a
//     Coordinates owns its values, so only moves carry a borrow on.
#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <span>
#include <utility>

#include "support/huge_pages.hpp"

namespace meshswap::swap {

class Coordinates {
 public:
  using value_type = double;
  using iterator = double*;
  using const_iterator = const double*;

  Coordinates() = default;
  Coordinates(LargeVector<double> owned) : owned_(std::move(owned)) { sync(); }  // NOLINT: a vector is coordinates
  Coordinates(std::initializer_list<double> values) : owned_(values) { sync(); }
  Coordinates(const Coordinates& other) : owned_(other.begin(), other.end()) { sync(); }
  Coordinates(Coordinates&& other) noexcept { *this = std::move(other); }
  Coordinates& operator=(const Coordinates& other) {
    if (this != &other) assign(other.begin(), other.end());
    return *this;
  }
  Coordinates& operator=(Coordinates&& other) noexcept {
    if (this == &other) return *this;
    owned_ = std::move(other.owned_);  // the buffer moves with its address: data_ stays valid
    data_ = other.data_;
    size_ = other.size_;
    borrowed_ = other.borrowed_;
    other.owned_.clear();
    other.borrowed_ = false;
    other.sync();
    return *this;
  }
  Coordinates& operator=(std::initializer_list<double> values) {
    assign(values.begin(), values.end());
    return *this;
  }

  /// The caller's values, used in place until something changes them (then copied).
  static Coordinates borrowed(std::span<const double> values) {
    Coordinates c;
    c.data_ = values.data();
    c.size_ = values.size();
    c.borrowed_ = true;
    return c;
  }
  bool is_borrowed() const { return borrowed_; }

  // ---- reading ----
  const double* data() const { return data_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const double& operator[](std::size_t i) const { return data_[i]; }
  const double* begin() const { return data_; }
  const double* end() const { return data_ + size_; }
  operator std::span<const double>() const { return {data_, size_}; }  // NOLINT: read as a span
  friend bool operator==(const Coordinates& a, const Coordinates& b) { return std::ranges::equal(a, b); }

  // ---- changing (a borrow is copied first) ----
  double& operator[](std::size_t i) { return own()[i]; }
  double* begin() { return own().data(); }
  double* end() { return own().data() + size_; }
  void push_back(double x) { change([&](auto& v) { v.push_back(x); }); }
  template <typename It>
  void insert(const double* at, It first, It last) {
    const auto offset = at - data_;
    change([&](auto& v) { v.insert(v.begin() + offset, first, last); });
  }
  void insert(const double* at, std::initializer_list<double> values) { insert(at, values.begin(), values.end()); }
  template <typename It>
  void assign(It first, It last) {
    LargeVector<double> fresh(first, last);  // first..last may be this object's own values
    owned_ = std::move(fresh);
    borrowed_ = false;
    sync();
  }
  void assign(std::size_t n, double x) { *this = Coordinates(LargeVector<double>(n, x)); }
  void reserve(std::size_t n) {
    if (borrowed_ && n <= size_) return;
    change([&](auto& v) { v.reserve(n); });
  }
  void resize(std::size_t n) {
    if (n == size_) return;
    change([&](auto& v) { v.resize(n); });
  }
  void clear() { *this = Coordinates(); }

 private:
  LargeVector<double>& own() {
    if (borrowed_) {
      owned_.assign(data_, data_ + size_);
      borrowed_ = false;
      sync();
    }
    return owned_;
  }
  template <typename Change>
  void change(Change&& f) {
    f(own());
    sync();
  }
  void sync() {
    data_ = owned_.data();
    size_ = owned_.size();
  }

  LargeVector<double> owned_;
  const double* data_ = nullptr;
  std::size_t size_ = 0;
  bool borrowed_ = false;
};

}  // namespace meshswap::swap
