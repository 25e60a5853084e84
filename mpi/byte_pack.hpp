#pragma once
// BytePack / ByteUnpack: a few vectors and strings as one run of bytes, for a broadcast; the
// reader takes them back in the order the writer put them.
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace meshswap::mpi {

class BytePack {
 public:
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <typename T, typename Allocator>
  void put_vector(const std::vector<T, Allocator>& values) {
    put_span(std::span<const T>(values));
  }
  template <typename T>
  void put_span(std::span<const T> values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(values.size());
    const auto* p = reinterpret_cast<const char*>(values.data());
    bytes_.insert(bytes_.end(), p, p + values.size() * sizeof(T));
  }
  void put_string(const std::string& s) { put_vector(std::vector<char>(s.begin(), s.end())); }
  std::vector<char>& bytes() { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class ByteUnpack {
 public:
  explicit ByteUnpack(const std::vector<char>& bytes) : bytes_(bytes) {}
  template <typename T>
  T take() {
    T value;
    take_raw(&value, sizeof(T));
    return value;
  }
  template <typename T, typename Allocator = std::allocator<T>>
  std::vector<T, Allocator> take_vector() {
    std::vector<T, Allocator> values(take<std::uint64_t>());
    take_raw(values.data(), values.size() * sizeof(T));
    return values;
  }
  std::string take_string() {
    const auto chars = take_vector<char>();
    return {chars.begin(), chars.end()};
  }

 private:
  void take_raw(void* into, std::size_t n) {
    if (at_ + n > bytes_.size()) throw std::logic_error("ByteUnpack: past the end");
    if (n) std::memcpy(into, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
};

}  // namespace meshswap::mpi
