// write_mesh: validate, choose the writer by format or extension, write through an OutputFile.
#include <array>
#include <utility>

#include "io/file_access.hpp"
#include "io/mesh_io.hpp"
#include "io/writers.hpp"

namespace meshswap::io {
namespace {

constexpr std::array<std::pair<OutputFormat, const char*>, 5> kNames{{{OutputFormat::msh41, "msh41"},
                                                                       {OutputFormat::msh22, "msh22"},
                                                                       {OutputFormat::vtk, "vtk"},
                                                                       {OutputFormat::vtu, "vtu"},
                                                                       {OutputFormat::medit, "mesh"}}};

/// The format a file's extension names (.vtu is written, never read: not a FileFormat).
OutputFormat natural_format(const std::filesystem::path& file) {
  if (file.extension() == ".vtu") return OutputFormat::vtu;
  try {
    switch (detail::format_of(file)) {
      case detail::FileFormat::Msh: return OutputFormat::msh41;
      case detail::FileFormat::Vtk: return OutputFormat::vtk;
      case detail::FileFormat::Medit: return OutputFormat::medit;
    }
  } catch (const MeshFileError&) {
  }
  throw MeshFileError(file, "unknown mesh file extension '" + file.extension().string() +
                                "' (meshswap writes .msh, .vtk, .vtu or .mesh)");
}

OutputFormat format_for(OutputFormat asked, const std::filesystem::path& file) {
  const OutputFormat natural = natural_format(file);
  if (asked == OutputFormat::by_extension) return natural;
  const bool fits = asked == natural || (asked == OutputFormat::msh22 && natural == OutputFormat::msh41);
  if (!fits)
    throw MeshFileError(file, std::string("the format ") + output_format_name(asked) + " does not fit the extension '" +
                                  file.extension().string() + "'");
  return asked;
}

}  // namespace

void check_output_format(const std::filesystem::path& file, OutputFormat format) {
  (void)format_for(format, file);
}

std::optional<OutputFormat> parse_output_format(std::string_view name) {
  for (const auto& [format, n] : kNames)
    if (name == n) return format;
  return std::nullopt;
}

const char* output_format_name(OutputFormat format) {
  for (const auto& [f, n] : kNames)
    if (f == format) return n;
  return "by-extension";
}

void write_mesh(const MeshData& mesh, const std::filesystem::path& file, OutputFormat format) {
  const OutputFormat chosen = format_for(format, file);
  try {
    validate_mesh_data(mesh, file);
  } catch (const MeshFileError& e) {
    throw MeshFileError(file, "refusing to write an invalid mesh: " + e.reason());
  }
  detail::OutputFile out(file);
  switch (chosen) {
    case OutputFormat::by_extension:
    case OutputFormat::msh41: detail::write_msh(mesh, out); break;
    case OutputFormat::msh22: detail::write_msh22(mesh, out); break;
    case OutputFormat::vtk: detail::write_vtk(mesh, out); break;
    case OutputFormat::vtu: detail::write_vtu(mesh, out); break;
    case OutputFormat::medit: detail::write_medit(mesh, out); break;
  }
  out.commit();
}

void write_mesh(const MeshData& mesh, const std::filesystem::path& file) {
  write_mesh(mesh, file, OutputFormat::by_extension);
}

}  // namespace meshswap::io
