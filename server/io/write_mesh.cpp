// write_mesh: validate, choose the writer by format or extension, write through an OutputFile.
#include <algorithm>
#include <array>
#include <functional>
#include <string>

#include "io/beside.hpp"
#include "io/mesh_io.hpp"
#include "io/validate_steps.hpp"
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

void detail::write_valid_mesh(const MeshData& mesh, const std::filesystem::path& file, OutputFormat format,
                              const std::function<void()>& before_commit) {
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
  if (before_commit) before_commit();  // a throw here leaves no file: `out` removes its temporary
  out.commit();
}

namespace {

/// `check`, its MeshFileError said as a refusal to write `file`.
void refusing_invalid(const std::filesystem::path& file, const std::function<void()>& check) {
  try {
    check();
  } catch (const MeshFileError& e) {
    throw MeshFileError(file, "refusing to write an invalid mesh: " + e.reason());
  }
}

}  // namespace

// What every writer reads is checked first (array sizes, vertex indices, coordinates, the
// classification's references: so the writers read in bounds); the cell structure is checked
// beside the writing, which fills a temporary file that is named `file` only once the checks
// passed. A mesh the checks refuse leaves no file and is said as a refusal, before any error
// of the writing itself.
void write_mesh(const MeshData& mesh, const std::filesystem::path& file, OutputFormat format) {
  format_for(format, file);  // an unknown extension is refused before the validation's work
  refusing_invalid(file, [&] {
    detail::check_arrays(mesh, file);
    detail::check_classification(mesh, file);
  });
  detail::Beside structure([&] { refusing_invalid(file, [&] { detail::check_cells_and_facets(mesh, file); }); });
  try {
    detail::write_valid_mesh(mesh, file, format, [&] { structure.wait(); });
  } catch (...) {
    structure.wait();  // the mesh's fault, if it has one, is what the caller hears
    throw;
  }
}

void write_mesh(const MeshData& mesh, const std::filesystem::path& file) {
  write_mesh(mesh, file, OutputFormat::by_extension);
}

}  // namespace meshswap::io
