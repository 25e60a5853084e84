#pragma once
// The options of `meshswap swap` that shape the swap itself (criteria, moves, limits, threads,
// patches), read into a SwapPlan: shared by meshswap swap and meshswap-mpi swap.
#include <filesystem>
#include <vector>

#include "io/mesh_io.hpp"

#include "cli_args.hpp"
#include "swap_run.hpp"

namespace meshswap::cli {

/// --criterion, --no-recursion, --no-edge-swap, --boundary-mutable, --max-edge-ring,
/// --no-attack, --only-worse-than, --time-limit, --block-faces, --threads, --patch-cells.
std::vector<OptionSpec> swap_plan_options();

/// The plan those options ask for; UsageError for a bad value.
SwapPlan swap_plan_of(const ParsedArgs& args);

/// OUT's format when --format is not given: a .msh keeps the version of a .msh input (2.x in,
/// 2.2 out: what older tools and meshio read best) and its encoding (binary 4.1 in, binary
/// 4.1 out), else the extension's (.msh: 4.1 text).
io::OutputFormat default_output_format(const std::filesystem::path& out, const io::ReadReport& read);

}  // namespace meshswap::cli
