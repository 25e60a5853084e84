#include "mesh_loading.hpp"

#include "api/mesh_file.hpp"

namespace meshswap::cli {

LoadedMesh load_mesh(const std::filesystem::path& file) {
  io::ReadReport report;
  db::MeshDb mesh = api::read_database(file, &report);
  return {std::move(mesh), report};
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
