// write_mesh: validate, choose the writer by format or extension, write through an OutputFile.
#include <algorithm>
#include <array>
#include <string>

#include "io/mesh_io.hpp"
#include "io/writers.hpp"

namespace meshswap::io {
namespace {

/// Each format: its command-line name and the extension it is written under; the first of an
/// extension is what the extension alone names.
struct FormatEntry {
  OutputFormat format;
  std::string_view name;
  std::string_view extension;
};
constexpr std::array<FormatEntry, 6> kFormats{{{OutputFormat::msh41, "msh41", ".msh"},
                                               {OutputFormat::msh41_binary, "msh41-binary", ".msh"},
                                               {OutputFormat::msh22, "msh22", ".msh"},
                                               {OutputFormat::vtk, "vtk", ".vtk"},
                                               {OutputFormat::vtu, "vtu", ".vtu"},
                                               {OutputFormat::medit, "mesh", ".mesh"}}};

OutputFormat format_for(OutputFormat asked, const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  const auto natural = std::find_if(kFormats.begin(), kFormats.end(), [&](const FormatEntry& f) { return f.extension == extension; });
  if (natural == kFormats.end())
    throw MeshFileError(file, "unknown mesh file extension '" + extension + "' (meshswap writes .msh, .vtk, .vtu or .mesh)");
  if (asked == OutputFormat::by_extension) return natural->format;
  const auto entry = std::find_if(kFormats.begin(), kFormats.end(), [&](const FormatEntry& f) { return f.format == asked; });
  if (entry->extension != extension)
    throw MeshFileError(file, "the format " + std::string(entry->name) + " does not fit the extension '" + extension + "'");
  return asked;
}

}  // namespace

void check_output_format(const std::filesystem::path& file, OutputFormat format) {
  (void)format_for(format, file);
}

std::optional<OutputFormat> parse_output_format(std::string_view name) {
  for (const auto& f : kFormats)
    if (f.name == name) return f.format;
  return std::nullopt;
}

const char* output_format_name(OutputFormat format) {
  for (const auto& f : kFormats)
    if (f.format == format) return f.name.data();  // the names are literals: terminated
  return "by-extension";
}

std::string output_format_names() {
  std::string out;
  for (const auto& f : kFormats) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

void detail::write_valid_mesh(const MeshData& mesh, const std::filesystem::path& file, OutputFormat format) {
  const OutputFormat chosen = format_for(format, file);
  detail::OutputFile out(file);
  switch (chosen) {
    case OutputFormat::by_extension:
    case OutputFormat::msh41: detail::write_msh(mesh, out, false); break;
    case OutputFormat::msh41_binary: detail::write_msh(mesh, out, true); break;
    case OutputFormat::msh22: detail::write_msh22(mesh, out); break;
    case OutputFormat::vtk: detail::write_vtk(mesh, out); break;
    case OutputFormat::vtu: detail::write_vtu(mesh, out); break;
    case OutputFormat::medit: detail::write_medit(mesh, out); break;
  }
  out.commit();
}

void write_mesh(const MeshData& mesh, const std::filesystem::path& file, OutputFormat format) {
  format_for(format, file);  // an unknown extension is refused before the validation's work
  try {
    validate_mesh_data(mesh, file);
  } catch (const MeshFileError& e) {
    throw MeshFileError(file, "refusing to write an invalid mesh: " + e.reason());
  }
  detail::write_valid_mesh(mesh, file, format);
}

void write_mesh(const MeshData& mesh, const std::filesystem::path& file) {
  write_mesh(mesh, file, OutputFormat::by_extension);
}

}  // namespace meshswap::io
