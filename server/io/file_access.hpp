#pragma once
// Which format a path names, and reading a file's bytes with a clear error (internal to io/).
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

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

  explicit FileBytes(swap::LargeVector<char> bytes) : bytes_(std::move(bytes)), view_(bytes_.data(), bytes_.size()) {}
  /// Takes over a read-only mapping of `size` bytes at `data` (munmap'd on destruction).
  FileBytes(const char* data, std::size_t size) : view_(data, size), mapped_(true) {}
  FileBytes(FileBytes&& other) noexcept;
  FileBytes& operator=(FileBytes&& other) noexcept;
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  ~FileBytes();

  std::string_view view() const { return view_; }
  operator std::string_view() const { return view(); }  // NOLINT: read as the text it is
  std::size_t size() const { return view_.size(); }
  bool mapped() const { return mapped_; }

 private:
  void unmap() noexcept;

  swap::LargeVector<char> bytes_;  // a file read into memory; empty when mapped
  std::string_view view_;
  bool mapped_ = false;
};

/// The whole file; MeshFileError if it does not exist, is not a regular file or cannot be read.
FileBytes read_file_bytes(const std::filesystem::path& file);

}  // namespace meshswap::io::detail
