#include "io/mesh_file_error.hpp"

namespace meshswap::io {

MeshFileError::MeshFileError(const std::filesystem::path& file, const std::string& reason)
    : std::runtime_error(file.string() + ": " + reason), file_(file), reason_(reason) {}

}  // namespace meshswap::io
