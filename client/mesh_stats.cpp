#include "mesh_stats.hpp"

#include <array>
#include <map>

#include "cli_args.hpp"
#include "db/convert.hpp"
#include "json_writer.hpp"
#include "quality/table.hpp"

namespace meshswap::cli {

quality::Statistics statistics_option(const ParsedArgs& args) {
  const auto name = args.value("stats");
  if (!name || *name == "basic") return quality::Statistics::basic;
  if (*name == "full") return quality::Statistics::full;
  throw UsageError("--stats must be basic or full, not '" + *name + "'");
}

MeshStats compute_stats(const db::MeshDb& mesh, const io::MeshData& flat, quality::Statistics statistics) {
  return compute_stats(flat, mesh.count(mesh.facet_type()), statistics);
}

MeshStats compute_stats(const io::MeshData& mesh, std::size_t faces, quality::Statistics statistics) {
  return compute_stats(mesh, faces, quality::summarize_quality(mesh.dim, mesh.xyz, mesh.cells, statistics));
}

MeshStats compute_stats(const io::MeshData& mesh, std::size_t faces, const quality::QualitySummary& quality) {
  MeshStats s;
  s.dim = mesh.dim;
  s.vertices = mesh.vertex_count();
  s.facets = faces;
  s.cells = mesh.cell_count();
  std::map<io::ModelRef, std::size_t> per_region;
  for (const io::ModelRef& r : mesh.cell_class) ++per_region[r];
  for (const io::ModelEntity& e : mesh.model) {  // in the model's order, as the database numbers them
    if (e.ref.dim != mesh.dim) continue;
    if (const auto it = per_region.find(e.ref); it != per_region.end()) s.regions.push_back({e.ref, e.name, it->second});
  }
  for (const io::ModelEntity& e : mesh.model) s.model_faces += e.ref.dim == s.dim - 1;
  s.quality = quality;
  return s;
}

std::string stats_text(const std::string& title, const MeshStats& s) {
  const bool three = s.dim == 3;
  std::string out = title + ": " + std::to_string(s.dim) + "D, " + std::to_string(s.vertices) + " vertices, " +
                    std::to_string(s.facets) + (three ? " faces, " : " edges, ") + std::to_string(s.cells) +
                    (three ? " tetrahedra" : " triangles") + "\n";
  for (const RegionCount& r : s.regions) {
    out += "  region (" + std::to_string(r.region.dim) + ", " + std::to_string(r.region.tag) + ")" +
           (r.name.empty() ? "" : " \"" + r.name + "\"") + ": " + std::to_string(r.cells) + " cells\n";
  }
  out += "  model " + std::string(three ? "faces" : "edges") + ": " + std::to_string(s.model_faces) + "\n";
  return out + quality::format_quality_table(s.quality, nullptr);
}

namespace {

/// {"5": n, "10": n, ...}: each count under the name of its angle.
template <std::size_t N>
void write_counts_by_angle(JsonWriter& j, const char* key, const std::array<double, N>& angles,
                           const std::array<std::size_t, N>& counts) {
  j.key(key).begin_object();
  for (std::size_t i = 0; i < N; ++i) j.key(std::to_string(static_cast<int>(angles[i]))).value(std::uint64_t{counts[i]});
  j.end_object();
}

}  // namespace

void write_quality_json(JsonWriter& j, const quality::QualitySummary& q) {
  j.begin_object();
  j.key("cells").value(std::uint64_t{q.cells});
  j.key("min_angle").value(q.min_angle_deg);
  j.key("max_angle").value(q.max_angle_deg);
  j.key("angle_bins").begin_array();
  for (std::size_t n : q.angle_bins) j.value(std::uint64_t{n});
  j.end_array();
  j.key("cells_min_below_10").value(std::uint64_t{q.cells_min_below_10()});
  j.key("cells_max_above_160").value(std::uint64_t{q.cells_max_above_160()});
  j.key("mean_min_sine").value(q.mean_min_sine);
  write_counts_by_angle(j, "cells_min_below", quality::kSmallAngleCounts, q.cells_min_below);
  write_counts_by_angle(j, "cells_max_above", quality::kLargeAngleCounts, q.cells_max_above);
  if (q.non_delaunay_facets) j.key("non_delaunay_facets").value(std::uint64_t{*q.non_delaunay_facets});
  j.end_object();
}

std::string stats_json(const std::string& file, const MeshStats& s, const io::ReadReport& report) {
  JsonWriter j;
  j.begin_object();
  j.key("file").value(file);
  j.key("dim").value(s.dim);
  j.key("vertices").value(std::uint64_t{s.vertices});
  j.key("facets").value(std::uint64_t{s.facets});
  j.key("cells").value(std::uint64_t{s.cells});
  j.key("regions").begin_array();
  for (const RegionCount& r : s.regions) {
    j.begin_object().key("dim").value(r.region.dim).key("tag").value(r.region.tag);
    j.key("name").value(r.name).key("cells").value(std::uint64_t{r.cells}).end_object();
  }
  j.end_array();
  j.key("model_faces").value(std::uint64_t{s.model_faces});
  j.key("angle").value(s.dim == 3 ? "dihedral" : "triangle");
  const quality::QualitySummary& q = s.quality;
  j.key("min_angle").value(q.min_angle_deg);
  j.key("max_angle").value(q.max_angle_deg);
  j.key("quality");
  write_quality_json(j, q);
  j.key("reoriented_cells").value(std::uint64_t{report.reoriented_cells});
  j.key("classification_inferred").value(report.classification_inferred);
  j.end_object();
  return j.str();
}

}  // namespace meshswap::cli
