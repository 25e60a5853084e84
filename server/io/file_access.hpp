#pragma once
// Which format a path names, and reading a file's bytes with a clear error (internal to io/).
#include <filesystem>
#include <string>
#include <string_view>

#include "support/huge_pages.hpp"

namespace meshswap::io::detail {

enum class FileFormat { Msh, Vtk, Vtu, Medit };

/// By extension: .msh, .vtk, .vtu, .mesh (lower case); anything else is a MeshFileError naming it.
FileFormat format_of(const std::filesystem::path& file);

/// A file's bytes, in memory that sits on huge pages once large (a 10^7-tet file is ~0.5 GB:
/// 4 KiB pages would cost 10^5 page faults before the first byte is parsed).
class FileBytes {
 public:
  explicit FileBytes(swap::LargeVector<char> bytes) : bytes_(std::move(bytes)) {}
  std::string_view view() const { return {bytes_.data(), bytes_.size()}; }
  operator std::string_view() const { return view(); }  // NOLINT: read as the text it is
  std::size_t size() const { return bytes_.size(); }

 private:
  swap::LargeVector<char> bytes_;
};

/// The whole file; MeshFileError if it does not exist, is not a regular file or cannot be read.
FileBytes read_file_bytes(const std::filesystem::path& file);

}  // namespace meshswap::io::detail
