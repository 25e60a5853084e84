#pragma once
// Copies between Api values (spans, vectors, strings) and capnp message fields.
//
// Readers of Text and Data are contiguous in the message, so a skeleton hands the Api a view
// into it (valid during the call). Lists are copied: a capnp list reader need not be a
// contiguous array of T (e.g. one written as a list of structs).
#include <cstddef>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <capnp/blob.h>

namespace meshswap::glue {

/// Largest element count of a capnp list (29 bits); `size` must fit.
inline constexpr std::size_t kMaxListSize = (std::size_t{1} << 29) - 1;

/// `size` as a capnp list length; ApiError(bad_array_size) when it does not fit.
unsigned wire_size(std::size_t size);

template <class Range>
unsigned size_of(const Range& values) {
  return wire_size(std::size(values));
}

inline std::string_view view_text(capnp::Text::Reader text) { return {text.cStr(), text.size()}; }

inline std::span<const std::byte> view_bytes(capnp::Data::Reader data) {
  return {reinterpret_cast<const std::byte*>(data.begin()), data.size()};
}

inline void write_text(capnp::Text::Builder out, std::string_view text) {
  if (!text.empty()) std::memcpy(out.begin(), text.data(), text.size());
}

inline void write_bytes(capnp::Data::Builder out, std::span<const std::byte> bytes) {
  if (!bytes.empty()) std::memcpy(out.begin(), bytes.data(), bytes.size());
}

inline void read_text(capnp::Text::Reader text, std::string& out) {
  out.assign(text.cStr(), text.size());
}

inline void read_bytes(capnp::Data::Reader data, std::vector<std::byte>& out) {
  const std::span<const std::byte> bytes = view_bytes(data);
  out.assign(bytes.begin(), bytes.end());
}

/// `out` is sized to match; it must have been initialized with size_of(values) elements.
template <class ListBuilder, class Range>
void write_list(ListBuilder out, const Range& values) {
  unsigned index = 0;
  for (const auto& value : values) out.set(index++, value);
}

/// Copies the list into `out` (resized, its capacity reused) and returns it as a span.
template <class ListReader, class T>
std::span<const T> read_list(ListReader list, std::vector<T>& out) {
  out.resize(list.size());
  for (unsigned index = 0; index < list.size(); ++index) out[index] = list[index];
  return out;
}

}  // namespace meshswap::glue
