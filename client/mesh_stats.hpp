#pragma once
// What `meshswap stats` reports of a mesh: counts per dimension and per region, and the
// quality summary of quality/summary.hpp.
#include <string>
#include <vector>

#include "db/mesh_db.hpp"
#include "io/mesh_io.hpp"
#include "quality/summary.hpp"

namespace meshswap::cli {

struct RegionCount {
  io::ModelRef region;
  std::string name;
  std::size_t cells = 0;
};

struct MeshStats {
  int dim = 0;
  std::size_t vertices = 0, facets = 0, cells = 0;
  std::size_t model_faces = 0;  // model entities of dimension dim-1
  std::vector<RegionCount> regions;
  quality::QualitySummary quality{};
};

class ParsedArgs;
/// --stats basic|full (absent: basic); UsageError for another value.
quality::Statistics statistics_option(const ParsedArgs& args);

/// basic (the default): without the non-Delaunay facet count (see quality::Statistics).
/// `flat` is db::to_mesh_data(mesh); the database gives the facet count.
MeshStats compute_stats(const db::MeshDb& mesh, const io::MeshData& flat,
                        quality::Statistics statistics = quality::Statistics::basic);
/// The same figures of a mesh read (read_mesh's data, `faces` its ReadReport's), without a
/// database: what `meshswap stats` measures.
MeshStats compute_stats(const io::MeshData& mesh, std::size_t faces,
                        quality::Statistics statistics = quality::Statistics::basic);
/// The same, its quality summary measured already (quality::summarize_quality of the mesh's
/// points and cells: beside the read's checks, io::ReadHooks::beside_checks).
MeshStats compute_stats(const io::MeshData& mesh, std::size_t faces, const quality::QualitySummary& quality);
class JsonWriter;
/// The quality figures as one JSON object (min_angle, max_angle, angle_bins, ...).
void write_quality_json(JsonWriter& j, const quality::QualitySummary& q);
std::string stats_text(const std::string& title, const MeshStats& stats);
/// The JSON document of `stats --json`, with the read report's facts.
std::string stats_json(const std::string& file, const MeshStats& stats, const io::ReadReport& report);

}  // namespace meshswap::cli
