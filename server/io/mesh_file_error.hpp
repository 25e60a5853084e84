#pragma once
// MeshFileError: a caller's bad mesh file (or an output path that cannot be written).
#include <filesystem>
#include <stdexcept>
#include <string>

namespace meshswap::io {

/// A caller's bad file: what() is "<file>: <reason>".
class MeshFileError : public std::runtime_error {
 public:
  MeshFileError(const std::filesystem::path& file, const std::string& reason);

  const std::filesystem::path& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::filesystem::path file_;
  std::string reason_;
};

}  // namespace meshswap::io
