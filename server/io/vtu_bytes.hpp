#pragma once
// The bytes of one binary .vtu DataArray (internal to vtu_arrays.cpp and its helpers): where
// they come from (raw appended bytes, or base64 decoded as far as it is asked for) and their
// [header][data] layout (vtu_arrays.hpp draws it).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace meshswap::io::detail {

struct VtuEncoding;

/// The array a fault is in: messages are "<file>: <label>: <reason>".
struct VtuArrayPlace {
  const std::filesystem::path& file;
  std::string label;
  [[noreturn]] void fail(const std::string& reason) const;
};

/// An array's [header][data] bytes from its first byte on. Raw bytes are viewed in place;
/// base64 is decoded group by group only as far as first() asks, so a size in a header costs
/// nothing beyond the text that is really there. Padding may end any group of four (a header
/// encoded apart from its data).
class VtuByteSource {
 public:
  VtuByteSource(std::string_view bytes, bool base64, const VtuArrayPlace& place)
      : in_(bytes), base64_(base64), place_(place) {}

  /// The first n bytes; a fault naming `what` ("its header") if fewer are there. The view
  /// lasts until the next call.
  std::string_view first(std::uint64_t n, const char* what);
  /// No more bytes than this are there (what a declared count is checked against).
  std::uint64_t bound() const;

 private:
  bool decode_group();  ///< false at the end of the text

  std::string_view in_;
  bool base64_;
  const VtuArrayPlace& place_;
  std::size_t pos_ = 0;  ///< base64: characters read
  std::string decoded_;  ///< base64: the bytes decoded so far
};

/// The array's data: after an uncompressed header, a view into the source; after a zlib
/// header, decompressed into `storage`. `check_size` is called with the data's byte count as
/// the header declares it, before any of the data is read or decompressed (it throws if the
/// count is wrong).
std::string_view vtu_data_bytes(VtuByteSource& source, const VtuEncoding& encoding, std::string& storage,
                                const std::function<void(std::uint64_t)>& check_size, const VtuArrayPlace& place);

}  // namespace meshswap::io::detail
