#pragma once
// The four linkages of one swap (DESIGN.md, "One algorithm, four linkages"):
//   native  the kernels on the database's own view
//   bypass  the Api views over the database's Api objects, called directly (virtual calls)
//   glue    the same views over the generated Stubs, through local capabilities of the
//           generated Skeletons (capnp messages, one process)
//   remote  the same Stubs over a socket to a meshswap-server process (remote_run.hpp)
#include <memory>
#include <optional>
#include <string_view>

#include "api/mesh_instance.hpp"
#include "api/mesh_interfaces.hpp"
#include "swap_run.hpp"
#include "views/api_mesh.hpp"

namespace meshswap::cli {

enum class Linkage { native, bypass, glue, remote };

std::optional<Linkage> parse_linkage(std::string_view name);
const char* linkage_name(Linkage linkage);
std::optional<views::CallPattern> parse_call_pattern(std::string_view name);
const char* call_pattern_name(views::CallPattern pattern);

using api::MeshInterfaces;

/// Runs the plan through the interfaces by bypass (called directly) or glue (through the
/// generated stubs and skeletons, in this process).
SwapRun run_through(const MeshInterfaces& on, Linkage linkage, const ApiCalls& how, const SwapPlan& plan,
                    const ProgressReport& progress = {});

/// Runs the plan on a mesh of this process through native, bypass or glue.
SwapRun run_in_process(const std::shared_ptr<api::MeshInstance>& mesh, Linkage linkage, const ApiCalls& how,
                       const SwapPlan& plan, const ProgressReport& progress = {});

}  // namespace meshswap::cli
