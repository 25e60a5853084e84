#pragma once
// The JSON report of `meshswap swap --report`.
#include <filesystem>
#include <string>

#include "mesh_stats.hpp"
#include "swap_run.hpp"

namespace meshswap::cli {

std::string swap_report_json(const MeshStats& before, const MeshStats& after, const SwapRun& run,
                             const std::string& linkage, const std::string& call_pattern, const std::string& db);

/// The line meshswap swap (and meshswap-mpi) prints after a run: "IN -> OUT: N swaps in S s;
/// CRITERION N in P passes KIND:N ...". `where` follows the time (" on 2 ranks, 19 rounds"),
/// and `passes` names a step's passes.
std::string swap_summary(const std::string& in, const std::string& out, const SwapRun& run,
                         const std::string& where = "", const std::string& passes = "passes");

/// The report is written after OUT: a report that surely cannot be written (its directory
/// missing or not writable, or the path a directory) is refused before any work, so that a
/// failed swap never leaves OUT replaced. MeshFileError naming it.
void check_report_path(const std::filesystem::path& file);

/// Writes the report atomically (temporary file, then rename); MeshFileError on failure.
void write_swap_report(const std::string& file, const MeshStats& before, const MeshStats& after, const SwapRun& run,
                       const std::string& linkage, const std::string& call_pattern, const std::string& db);

}  // namespace meshswap::cli
