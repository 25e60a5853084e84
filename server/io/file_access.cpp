#include "io/file_access.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <utility>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/mesh_file_error.hpp"

namespace meshswap::io::detail {

FileFormat format_of(const std::filesystem::path& file) {
  const auto ext = file.extension().string();
  if (ext == ".msh") return FileFormat::Msh;
  if (ext == ".vtk") return FileFormat::Vtk;
  if (ext == ".vtu") return FileFormat::Vtu;
  if (ext == ".mesh") return FileFormat::Medit;
  throw MeshFileError(file, "unknown mesh file extension '" + ext + "' (expected .msh, .vtk, .vtu or .mesh)");
}

void FileBytes::Unmap::operator()(const char* data) const { ::munmap(const_cast<char*>(data), size); }

namespace {

struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// Sized once and read straight into place; a file that grows meanwhile is still read to its
// end, one that shrinks to where it ends.
FileBytes read_into_memory(const std::filesystem::path& file, int fd, std::size_t size) {
  swap::LargeVector<char> bytes(size);
  std::size_t got = 0;
  for (;;) {
    if (got == bytes.size()) bytes.resize(bytes.size() + (std::size_t{1} << 16));
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw MeshFileError(file, std::string("cannot be read: ") + std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  bytes.resize(got);
  return FileBytes(std::move(bytes));
}

}  // namespace

FileBytes read_file_bytes(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw MeshFileError(file, "file does not exist");
  if (!std::filesystem::is_regular_file(status)) throw MeshFileError(file, "not a regular file");
  const Descriptor in{::open(file.c_str(), O_RDONLY | O_CLOEXEC)};
  if (in.fd < 0) throw MeshFileError(file, std::string("cannot be opened for reading: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(in.fd, &st) != 0) throw MeshFileError(file, std::string("cannot be read: ") + std::strerror(errno));
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size >= FileBytes::kMappedFrom) {
    // The mapping keeps the file's pages after the descriptor is closed; populated at once,
    // so that parsing takes no page fault per 4 KiB.
    void* at = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, in.fd, 0);
    if (at != MAP_FAILED) {
      ::madvise(at, size, MADV_SEQUENTIAL);
      return FileBytes(static_cast<const char*>(at), size);
    }
    // A file system that maps nothing (some network or special ones) is read as a small file.
  }
  return read_into_memory(file, in.fd, size);
}

}  // namespace meshswap::io::detail
