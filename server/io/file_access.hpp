#pragma once
// Which format a path names, and reading a file's bytes with a clear error (internal to io/).
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "support/huge_pages.hpp"

namespace meshswap::io::detail {

enum class FileFormat { Msh, Vtk, Vtu, Medit };

/// By extension: .msh, .vtk, .vtu, .mesh (lower case); anything else is a MeshFileError naming it.
FileFormat format_of(const std::filesystem::path& file);

/// A file's bytes, read-only. A large file (kMappedFrom bytes or more) is mapped, not copied:
/// its pages are the ones the kernel already caches, so reading it asks for no fresh memory
/// (at 10^7 tets the file is ~0.5 GB, and fresh memory was most of its reading time: each
/// huge page zeroed before the copy into it). A smaller file is read into memory.
///
/// A mapped file cut short by another process while it is parsed ends the process (SIGBUS),
/// as any mapping does; nothing has been written by then. One replaced (a new file renamed
/// over it, as meshswap's own writes do) is read as it was when opened.
class FileBytes {
 public:
  static constexpr std::size_t kMappedFrom = std::size_t{16} << 20;

  explicit FileBytes(swap::LargeVector<char> bytes) : bytes_(std::move(bytes)) {}
  /// Takes over a read-only mapping of `size` bytes at `data` (unmapped when this goes).
  FileBytes(const char* data, std::size_t size) : mapping_(data, Unmap{size}) {}

  std::string_view view() const {
    if (mapping_) return {mapping_.get(), mapping_.get_deleter().size};
    return {bytes_.data(), bytes_.size()};
  }
  operator std::string_view() const { return view(); }  // NOLINT: read as the text it is
  std::size_t size() const { return view().size(); }
  bool mapped() const { return mapping_ != nullptr; }

 private:
  struct Unmap {
    std::size_t size;
    void operator()(const char* data) const;
  };
  swap::LargeVector<char> bytes_;               // a file read into memory; empty when mapped
  std::unique_ptr<const char, Unmap> mapping_;  // a file mapped; null when read into memory
};

/// The whole file; MeshFileError if it does not exist, is not a regular file or cannot be read.
FileBytes read_file_bytes(const std::filesystem::path& file);

}  // namespace meshswap::io::detail
