#pragma once
// The JSON report of `meshswap swap --report`.
#include <filesystem>
#include <string>

#include "mesh_stats.hpp"
#include "swap_run.hpp"

namespace meshswap::cli {

std::string swap_report_json(const MeshStats& before, const MeshStats& after, const SwapRun& run,
                             const std::string& linkage, const std::string& call_pattern, const std::string& db);

/// The report is written after OUT: a report that surely cannot be written (its directory
/// missing or not writable, or the path a directory) is refused before any work, so that a
/// failed swap never leaves OUT replaced. MeshFileError naming it.
void check_report_path(const std::filesystem::path& file);

/// Writes the report atomically (temporary file, then rename); MeshFileError on failure.
void write_swap_report(const std::string& file, const MeshStats& before, const MeshStats& after, const SwapRun& run,
                       const std::string& linkage, const std::string& call_pattern, const std::string& db);

}  // namespace meshswap::cli
