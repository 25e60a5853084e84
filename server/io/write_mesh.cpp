// write_mesh: validate, choose the writer by extension, write through an OutputFile.
#include "io/file_access.hpp"
#include "io/mesh_io.hpp"
#include "io/writers.hpp"

namespace meshswap::io {

void write_mesh(const MeshData& mesh, const std::filesystem::path& file) {
  const auto format = detail::format_of(file);
  try {
    validate_mesh_data(mesh, file);
  } catch (const MeshFileError& e) {
    throw MeshFileError(file, "refusing to write an invalid mesh: " + e.reason());
  }
  detail::OutputFile out(file);
  switch (format) {
    case detail::FileFormat::Msh: detail::write_msh(mesh, out); break;
    case detail::FileFormat::Vtk: detail::write_vtk(mesh, out); break;
    case detail::FileFormat::Medit: detail::write_medit(mesh, out); break;
  }
  out.commit();
}

}  // namespace meshswap::io
