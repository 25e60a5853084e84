#include "io/file_access.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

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

FileBytes read_file_bytes(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw MeshFileError(file, "file does not exist");
  if (!std::filesystem::is_regular_file(status)) throw MeshFileError(file, "not a regular file");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!in) throw MeshFileError(file, std::string("cannot be opened for reading: ") + std::strerror(errno));
  // Sized once and read straight into place; a file that grows meanwhile is still read to its
  // end, one that shrinks to where it ends.
  swap::LargeVector<char> bytes;
  const auto size = std::filesystem::file_size(file, ec);
  bytes.resize(ec ? 0 : static_cast<std::size_t>(size));
  std::size_t got = std::fread(bytes.data(), 1, bytes.size(), in.get());
  bytes.resize(got);
  char buffer[1 << 16];
  while (!std::ferror(in.get()) && (got = std::fread(buffer, 1, sizeof buffer, in.get())) > 0)
    bytes.insert(bytes.end(), buffer, buffer + got);
  if (std::ferror(in.get())) throw MeshFileError(file, std::string("cannot be read: ") + std::strerror(errno));
  return FileBytes(std::move(bytes));
}

}  // namespace meshswap::io::detail
