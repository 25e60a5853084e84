#include "mesh_loading.hpp"

#include <future>
#include <utility>

#include "api/mesh_file.hpp"

namespace meshswap::cli {

MeasuredMesh load_and_measure(const std::filesystem::path& file, quality::Statistics statistics) {
  io::ReadReport report;
  io::CellFacetSort sort;
  const io::MeshData data = io::read_mesh(file, &report, {.sort = &sort});
  auto stats = std::async(std::launch::async, [&] { return compute_stats(data, report.faces, statistics); });
  db::MeshDb mesh = api::database_of(data, std::move(sort), file);  // if it throws, stats' future waits for its thread
  return {std::move(mesh), report, stats.get()};
}

std::string describe_read_report(const std::filesystem::path& file, const io::ReadReport& report) {
  std::string out;
  if (report.reoriented_cells > 0) {
    out += file.string() + ": re-oriented " + std::to_string(report.reoriented_cells) +
           (report.all_reoriented ? " cells (all of them were inverted)" : " inverted cells") + "\n";
  }
  if (report.merged_facet_copies > 0) {
    out += file.string() + ": " + std::to_string(report.merged_facet_copies) +
           " facets listed again (as CGAL writes each surface facet, once from each side) read as one";
    if (report.interface_faces_from_pairs > 0)
      out += "; " + std::to_string(report.interface_faces_from_pairs) +
             " interfaces named by a pair of references, each its own model face";
    out += "\n";
  }
  if (!report.regions_ignored.empty()) out += file.string() + ": " + report.regions_ignored + "\n";
  if (report.classification_inferred) {
    const std::string regions = report.regions == 1 ? "one region" : std::to_string(report.regions) + " regions";
    const std::string from =
        report.regions_from.empty() ? "" : " (from " + report.regions_section + " " + report.regions_from + ")";
    out += file.string() + ": no facet classification in the file: " + regions + from +
           ", boundary and interfaces grouped into " + std::to_string(report.inferred_model_faces) + " flat model faces\n";
  }
  return out;
}

}  // namespace meshswap::cli
