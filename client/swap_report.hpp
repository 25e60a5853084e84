#pragma once
// The JSON report of `meshswap swap --report`.
#include <string>

#include "mesh_stats.hpp"
#include "swap_run.hpp"

namespace meshswap::cli {

std::string swap_report_json(const MeshStats& before, const MeshStats& after, const SwapRun& run,
                             const std::string& linkage, const std::string& call_pattern, const std::string& db);

/// Writes the report atomically (temporary file, then rename); MeshFileError on failure.
void write_swap_report(const std::string& file, const MeshStats& before, const MeshStats& after, const SwapRun& run,
                       const std::string& linkage, const std::string& call_pattern, const std::string& db);

}  // namespace meshswap::cli
