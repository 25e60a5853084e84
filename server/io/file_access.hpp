#pragma once
// Which format a path names, and reading a file's bytes with a clear error (internal to io/).
#include <filesystem>
#include <string>

namespace meshswap::io::detail {

enum class FileFormat { Msh, Vtk, Vtu, Medit };

/// By extension: .msh, .vtk, .vtu, .mesh (lower case); anything else is a MeshFileError naming it.
FileFormat format_of(const std::filesystem::path& file);

/// The whole file; MeshFileError if it does not exist, is not a regular file or cannot be read.
std::string read_file_bytes(const std::filesystem::path& file);

}  // namespace meshswap::io::detail
