#include "mesh_loading.hpp"

#include "db/convert.hpp"
#include "db/error.hpp"

namespace meshswap::cli {

LoadedMesh load_mesh(const std::filesystem::path& file) {
  io::ReadReport report;
  io::MeshData data = io::read_mesh(file, &report);
  try {
    db::MeshDb mesh = db::from_mesh_data(data);
    const auto problems = mesh.problems();
    if (!problems.empty()) throw io::MeshFileError(file, "invalid mesh: " + problems.front());
    return {std::move(mesh), report};
  } catch (const db::DbError& e) {
    throw io::MeshFileError(file, e.what());
  }
}

std::string describe_read_report(const std::filesystem::path& file, const io::ReadReport& report) {
  std::string out;
  if (report.reoriented_cells > 0) {
    out += file.string() + ": re-oriented " + std::to_string(report.reoriented_cells) +
           (report.all_reoriented ? " cells (all of them were inverted)" : " inverted cells") + "\n";
  }
  if (report.classification_inferred) {
    out += file.string() + ": no classification in the file: one region, boundary grouped into " +
           std::to_string(report.inferred_model_faces) + " flat model faces\n";
  }
  return out;
}

}  // namespace meshswap::cli
