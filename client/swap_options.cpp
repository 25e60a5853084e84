#include "swap_options.hpp"

#include "support/available_cores.hpp"

namespace meshswap::cli {

std::vector<OptionSpec> swap_plan_options() {
  return {{"criterion", true},   {"no-recursion", false},    {"no-edge-swap", false}, {"boundary-mutable", false},
          {"max-edge-ring", true}, {"no-attack", false},     {"only-worse-than", true}, {"time-limit", true},
          {"block-faces", true}, {"threads", true},          {"patch-cells", true}};
}

SwapPlan swap_plan_of(const ParsedArgs& args) {
  SwapPlan plan;
  plan.criteria = parse_criteria(args.value("criterion").value_or("delaunay"));
  plan.recursion = !args.has("no-recursion");
  plan.edge_swapping = !args.has("no-edge-swap");
  plan.boundary_mutable = args.has("boundary-mutable");
  plan.max_edge_ring = static_cast<int>(args.number("max-edge-ring", swap::kMaxEdgeRing, 3, swap::kMaxEdgeRing));
  plan.attack_worst = !args.has("no-attack");
  plan.only_worse_than_deg = args.real_between("only-worse-than", 0.0, 90.0);
  plan.time_limit_seconds = args.real_between("time-limit", 0.0, 1e9);
  if (args.has("block-faces")) plan.faces_per_block = args.number("block-faces", 0, 0, std::uint64_t{1} << 40);
  if (auto threads = args.value("threads")) {
    plan.threads = *threads == "all" ? swap::available_cores() : static_cast<unsigned>(args.number("threads", 1, 1, 1024));
  }
  if (args.has("patch-cells")) plan.cells_per_patch = args.number("patch-cells", 0, 0, std::uint64_t{1} << 40);
  return plan;
}

io::OutputFormat default_output_format(const std::filesystem::path& out, const io::ReadReport& read) {
  if (out.extension() != ".msh") return io::OutputFormat::by_extension;
  if (read.msh_version.starts_with("2")) return io::OutputFormat::msh22;
  if (read.msh_binary) return io::OutputFormat::msh41_binary;
  return io::OutputFormat::by_extension;
}

}  // namespace meshswap::cli
