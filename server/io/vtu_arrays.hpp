#pragma once
// The values of a .vtu DataArray (internal to io/), in each of the forms VTK writes:
//   format="ascii"     whitespace-separated numbers
//   format="binary"    base64 of [header][data] inline
//   format="appended"  [header][data] at offset= into <AppendedData>: raw bytes, or base64
//                      (the offset then counts base64 characters)
// The header is of the file's header_type (UInt32 or UInt64) and byte order:
//   uncompressed  [byte count of the data]
//   zlib          [blocks n][block size][last block's size, 0: a whole block][compressed
//                 size of each of the n blocks], then the n zlib streams one after another;
//                 every block but the last holds `block size` bytes uncompressed.
// A header's base64 may be encoded apart from its data's (padding between them) or with it:
// both decode to the same bytes. Every size a header declares is checked against the bytes
// present before anything is allocated for it, and a zlib block's output grows with what
// zlib really gives, never by what the header claims.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/vtu_document.hpp"

namespace meshswap::io::detail {

/// How a file's binary data is written (VTKFile's attributes) and where its appended bytes are.
struct VtuEncoding {
  bool big_endian = false;
  int header_bytes = 4;  ///< UInt32: 4, UInt64: 8
  bool zlib = false;
  bool has_appended = false;
  bool appended_base64 = false;
  std::string_view appended;  ///< after the '_'
};

/// How many values an array must hold, and what says so, for messages ("NumberOfCells").
struct VtuExpected {
  std::int64_t values = 0;
  std::string because;
};

/// The array's values as doubles (any type). `expected`: the count it must hold; nullopt: as
/// many as it holds (NumberOfTuples x components if it says). MeshFileError(file, reason)
/// naming the array for any fault.
std::vector<double> vtu_reals(const VtuDataArray& array, const VtuEncoding& encoding,
                              const std::optional<VtuExpected>& expected, const std::filesystem::path& file);

/// The same for an array of an integer type (Int8 .. UInt64); another type is an error.
std::vector<std::int64_t> vtu_integers(const VtuDataArray& array, const VtuEncoding& encoding,
                                       const std::optional<VtuExpected>& expected, const std::filesystem::path& file);

}  // namespace meshswap::io::detail
