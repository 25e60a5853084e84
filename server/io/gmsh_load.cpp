// load_with_gmsh, gmsh_nodes_per_type and the shapes: the io side of the calls into gmsh
// (gmsh_calls.hpp), each holding a GmshSession and turning a failure into its error.
#include <stdexcept>
#include <string>

#include "io/element_types.hpp"
#include "io/gmsh_calls.hpp"
#include "io/gmsh_model.hpp"
#include "io/gmsh_session.hpp"
#include "io/mesh_file_error.hpp"
#include "io/mesh_io.hpp"

namespace meshswap::io::detail {
namespace {

/// A session, or the reason gmsh could not be loaded or started as the file's error.
GmshSession session_for(const std::filesystem::path& file) {
  try {
    return GmshSession();
  } catch (const GmshUnavailable& e) {
    throw MeshFileError(file, std::string("gmsh reads files like this one, and ") + e.what());
  }
}

}  // namespace

GmshModel load_with_gmsh(const std::filesystem::path& file) {
  const GmshSession session = session_for(file);
  GmshModel model;
  std::string reason;
  if (!gmsh_calls().open_file(file.string(), &model, &reason)) throw MeshFileError(file, reason);
  return model;
}

int gmsh_nodes_per_type(int type) {
  if (const int listed = listed_nodes_per_type(type); listed > 0) return listed;
  const GmshSession session;
  return gmsh_calls().nodes_per_type(type);
}

}  // namespace meshswap::io::detail

namespace meshswap::io {

MeshData mesh_gmsh_shape(const GmshShape& shape, const std::string& label, ReadReport* report) {
  const GmshSession session;
  detail::GmshModel model;
  std::string reason;
  if (!detail::gmsh_calls().mesh_shape(shape, &model, &reason)) throw std::runtime_error(label + ": gmsh failed: " + reason);
  return checked_mesh(detail::to_mesh_data(model, detail::FileFormat::Msh, label), label, report);
}

}  // namespace meshswap::io
