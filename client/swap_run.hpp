#pragma once
// Running a list of swap criteria over a whole mesh, on the embedded database's own view (the
// native linkage) or through the IDL's interfaces (bypass, glue, remote: views/api_views.hpp),
// timing the swapping alone.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "criteria/criterion.hpp"
#include "db/mesh_db.hpp"
#include "swap3d/edge_star.hpp"
#include "views/api_mesh.hpp"

namespace meshswap::cli {

struct SwapPlan {
  std::vector<swap::Criterion> criteria;  // run in order
  bool recursion = true;
  const swap::QualMeasure* user = nullptr;  // for Criterion::user
  bool edge_swapping = true;                // 3D
  bool boundary_mutable = false;            // 3D
  int max_edge_ring = swap::kMaxEdgeRing;   // 3D
  bool attack_worst = true;                 // 3D quality criteria: attack the worst tets (Swap3DSettings)
  std::optional<double> only_worse_than_deg;  // 3D: work only around tets with a dihedral under it (or over 180 - it)
  /// 3D: stop swapping this long after the run starts (each swap whole), the steps after it
  /// not run.
  std::optional<double> time_limit_seconds;
  /// 3D worst-first passes: blocks of about this many faces, in meshes of any size (0: one
  /// block); unset: Swap3DSettings' default (blocks only in large meshes).
  std::optional<std::size_t> faces_per_block;
  /// 3D, threads > 0: a mesh swap::PatchSettings cuts into patches is swapped by rounds of
  /// patches (swap/parallel/patch_rounds.hpp) on `threads` threads, the same output for any
  /// number of them. threads 0: one thread, the whole mesh at once (the serial kernel's own
  /// order).
  unsigned threads = 0;
  std::optional<std::size_t> cells_per_patch;  // unset: PatchSettings' default
};

struct SwapStep {
  swap::Criterion criterion;
  std::size_t passes = 0;
  std::size_t swaps = 0;
  std::size_t flips = 0;  // 3D: swaps as elementary face flips (swap3d/swapper3d.hpp); 2D: = swaps
  std::map<std::string, std::size_t> by_kind;  // 3D: "2-3", "3-2", "2-2", "4-4", "edge-N"
  bool pass_limit_hit = false;
  bool deadline_hit = false;  // stopped at the plan's deadline
  double seconds = 0;  // this step's swap_all (the view's making and the last sends are the run's)
};

/// Calls of one interface method during a run (the generated counting decorators').
struct MethodCalls {
  std::string method;  // "Mesh.getEntAdj"
  std::uint64_t calls = 0;
  double seconds = 0;  // inside the calls, callees included
};

struct SwapRun {
  std::vector<SwapStep> steps;
  std::vector<MethodCalls> calls;  // when counted: every method called at least once
  std::size_t swaps() const { return total(&SwapStep::swaps); }
  std::size_t flips() const { return total(&SwapStep::flips); }
  double seconds = 0;  // swapping only: no file work, no quality summaries

 private:
  std::size_t total(std::size_t SwapStep::*field) const {
    std::size_t sum = 0;
    for (const SwapStep& s : steps) sum += s.*field;
    return sum;
  }
};

/// "delaunay,max-min-sine" -> the criteria; UsageError for an unknown name.
std::vector<swap::Criterion> parse_criteria(const std::string& list);

/// Told the criterion, its passes so far and its swaps so far, now and then on long runs.
using ProgressReport = std::function<void(swap::Criterion, std::size_t passes, std::size_t swaps)>;

/// The native linkage: the kernels on the database's own views.
SwapRun run_swaps(db::MeshDb& mesh, const SwapPlan& plan, const ProgressReport& progress = {});

/// How a run through the interfaces calls them.
struct ApiCalls {
  views::CallPattern pattern = views::CallPattern::block;
  bool counted = false;  // through the generated counting decorators, into SwapRun::calls
};

/// Through the interfaces only (the mesh's root set).
SwapRun run_swaps(views::ApiMesh api, const ApiCalls& how, const SwapPlan& plan, const ProgressReport& progress = {});

}  // namespace meshswap::cli
