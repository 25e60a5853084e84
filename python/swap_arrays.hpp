#pragma once
// swap_arrays: a mesh given as flat arrays swapped in process, on the embedded database's own
// view (the native linkage): what the Python module calls, and what `meshswap swap` does with
// a file, minus the file.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "criteria/criterion.hpp"
#include "quality/summary.hpp"
#include "support/coordinates.hpp"
#include "swap3d/edge_star.hpp"

namespace meshswap::python {

struct ArraySwapOptions {
  std::vector<swap::Criterion> criteria{swap::Criterion::delaunay};  // run in order
  const swap::QualMeasure* user = nullptr;  // for Criterion::user
  bool recursion = true;
  bool edge_swapping = true;     // 3D
  bool boundary_mutable = false;  // 3D
  int max_edge_ring = swap::kMaxEdgeRing;  // 3D
  bool attack = true;            // 3D quality criteria: attack the bad tets (cli::SwapPlan::attack_worst)
  std::optional<double> only_worse_than_deg;  // 3D (cli::SwapPlan)
  std::optional<double> time_limit_seconds;   // 3D: the swap stops after this long (cli::SwapPlan)
  /// 3D: 0, the serial kernel; N > 0, rounds of patches on N threads (cli::SwapPlan).
  unsigned threads = 0;
  std::size_t patch_cells = 0;  // with threads: patches of about this many tets (0: the default)
  quality::Statistics statistics = quality::Statistics::basic;  // the report's quality (--stats)
  /// Called now and then during a long swap; may throw to stop it (nothing is returned then).
  std::function<void()> poll;
};

struct ArraySwapResult {
  std::vector<std::int64_t> cells;  ///< dim+1 point indices per cell, positively oriented
  std::vector<std::int32_t> regions;  ///< one per cell
  std::string report_json;          ///< as `meshswap swap --report` writes it
  std::size_t reoriented_cells = 0;  ///< inverted cells given, re-oriented before the swap
  bool points_read_in_place = false;  ///< borrowed points, never copied from start to end
};

/// dim 2 (triangles, z = 0) or 3 (tets); xyz: 3 coordinates per point, taken over by the
/// database; borrowed ones are read in place to the end (the caller keeps them alive and
/// unchanged until this returns; no swap moves a point); cells: dim+1 point
/// indices per cell; regions: one positive tag per cell, or empty for one region (1). The
/// boundary and interfaces are classified as for a file without facets (one model face per
/// flat side). Throws io::MeshFileError naming "arrays" for a bad mesh (a cell index out of
/// range, a flat cell, a facet on three cells, ...); inverted cells are re-oriented, as a
/// file's are, and counted in the report.
ArraySwapResult swap_arrays(int dim, swap::Coordinates xyz, std::span<const std::int64_t> cells,
                            std::span<const std::int64_t> regions, const ArraySwapOptions& options);

}  // namespace meshswap::python
