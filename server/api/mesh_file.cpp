#include "api/mesh_file.hpp"

#include "db/convert.hpp"
#include "db/error.hpp"

namespace meshswap::api {

db::MeshDb read_database(const std::filesystem::path& file, io::ReadReport* report) {
  const io::MeshData data = io::read_mesh(file, report);
  try {
    db::MeshDb mesh = db::from_mesh_data(data);
    const auto problems = mesh.problems();
    if (!problems.empty()) throw io::MeshFileError(file, "invalid mesh: " + problems.front());
    return mesh;
  } catch (const db::DbError& e) {
    throw io::MeshFileError(file, e.what());
  }
}

}  // namespace meshswap::api
