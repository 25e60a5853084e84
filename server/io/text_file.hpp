#pragma once
// Writing a whole text file (reports, JSON) the way write_mesh writes meshes.
#include <filesystem>
#include <string_view>

namespace meshswap::io {

/// Writes `text` to a temporary file beside `file` and renames it into place when complete;
/// on failure no file is left and MeshFileError(file, why) is thrown.
void write_text_file(const std::filesystem::path& file, std::string_view text);

}  // namespace meshswap::io
