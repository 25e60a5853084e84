#include "mpi_swap.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>

#include "cell_record.hpp"
#include "commands.hpp"
#include "distributed_rounds.hpp"
#include "failure.hpp"
#include "mesh_loading.hpp"
#include "mesh_soup.hpp"
#include "mpi_comm.hpp"
#include "plan_runner.hpp"
#include "quality/table.hpp"
#include "swap_options.hpp"
#include "swap_report.hpp"

namespace meshswap::mpi {

namespace {

constexpr int kRoot = 0;
constexpr std::uint64_t kLeastCellsPerPatch = std::uint64_t{1} << 15;
constexpr std::uint64_t kMostCellsPerPatch = std::uint64_t{1} << 18;

// What rank 0 holds from reading to writing: the mesh without its cells, the soup's models,
// the quality before, OUT's format.
struct RootState {
  io::MeshData rest;
  std::vector<io::ModelRef> models;
  cli::MeshStats before{};
  io::OutputFormat format = io::OutputFormat::by_extension;
};

// Rank 0: reads IN into its soup. Every rank then holds the soup's coordinates, models'
// dimensions and box, and rank 0 the cells; the others an empty part.
struct Distributed {
  std::vector<std::array<double, 3>> coords;
  swap::TetSoup part;
  swap::PatchBox box{};
};

// The counts and quality of a report (regions and model faces are not counted).
cli::MeshStats stats_of(const io::MeshData& mesh, quality::Statistics statistics) {
  cli::MeshStats s;
  s.dim = mesh.dim;
  s.vertices = mesh.vertex_count();
  s.facets = mesh.facet_count();
  s.cells = mesh.cell_count();
  s.quality = quality::summarize_quality(mesh.dim, mesh.xyz, mesh.cells, statistics);
  return s;
}

void read_on_root(const MpiSwapJob& job, RootState& root, Distributed& d) {
  io::check_output_format(job.out, job.format.value_or(io::OutputFormat::by_extension));  // before any work
  if (job.report) cli::check_report_path(*job.report);
  io::ReadReport report;
  io::MeshData mesh = io::read_mesh(job.in, &report);
  std::cerr << cli::describe_read_report(job.in, report);
  if (mesh.dim != 3) {
    throw io::MeshFileError(job.in, "meshswap-mpi swaps tetrahedral meshes and this one is 2D (meshswap swap swaps it)");
  }
  root.format = job.format.value_or(cli::default_output_format(job.out, report));
  root.before = stats_of(mesh, job.statistics);
  MeshSoup soup = soup_of_mesh(mesh);
  root.rest = std::move(mesh);
  root.models = std::move(soup.models);
  d.coords = std::move(soup.coords);
  d.part = std::move(soup.soup);
  d.part.coords = d.coords;
  d.box = swap::box_of(d.part);
}

void share_coordinates(MPI_Comm comm, Distributed& d) {
  broadcast(d.coords, kRoot, comm);
  d.part.coords = d.coords;
  broadcast(d.part.model_dims, kRoot, comm);
  broadcast_bytes(&d.box, sizeof d.box, kRoot, comm);
}

// Patches of --patch-cells tets where it is given; else larger than the threaded swap's for a
// large mesh: about 16 blocks a thread of each rank, of 32,768 tets at the least and 262,144 at
// the most. The fewer the blocks, the fewer the seams whose tets the rounds after the first try
// again: on the ~10^7-tet grid and 2 ranks, 262,144 swaps 1.3 times as fast as 32,768.
swap::PatchSettings patch_settings(MPI_Comm comm, const cli::SwapPlan& plan, const swap::TetSoup& part) {
  swap::PatchSettings patches = cli::patch_settings(plan);
  const std::uint64_t cells = all_reduce<std::uint64_t>(part.cell_count(), MPI_SUM, comm);
  if (!plan.cells_per_patch) {
    const std::uint64_t blocks = 16 * static_cast<std::uint64_t>(size_of(comm)) * std::max(plan.threads, 1u);
    patches.cells_per_patch = std::clamp<std::uint64_t>(cells / blocks, kLeastCellsPerPatch, kMostCellsPerPatch);
  }
  return patches;
}

cli::SwapRun swap_everywhere(MPI_Comm comm, const MpiSwapJob& job, Distributed& d, std::size_t& rounds) {
  const cli::SwapPlan& plan = job.plan;
  const bool speaks = job.progress && rank_of(comm) == kRoot;
  check(MPI_Barrier(comm), "MPI_Barrier");
  cli::SwapRun run;
  const auto start = std::chrono::steady_clock::now();
  const cli::Deadline deadline = cli::deadline_of(plan, start);
  DistributedRounds distributed(comm, d.part, d.box, patch_settings(comm, plan, d.part));
  cli::run_steps(plan, run, [&](swap::Criterion c) {
    auto said = [&](const RoundFacts& f) {  // on every rank: its facts are collective
      if (!speaks) return;
      std::cerr << swap::criterion_name(c) << ": round " << f.round + 1 << (f.whole ? " (whole)" : "") << ", "
                << f.in_play << " tets in play, " << f.swaps << " swaps so far, " << f.seconds << " s\n";
    };
    return cli::step_of(c, distributed.swap_all(cli::settings_3d(plan, c, deadline), said));
  });
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rounds = distributed.rounds();
  return run;
}

std::vector<CellRecord> records_of(const swap::TetSoup& part) {
  std::vector<CellRecord> records(part.cell_count());
  for (std::size_t c = 0; c < records.size(); ++c) records[c] = record_of(part, c);
  return records;
}

void write_on_root(const MpiSwapJob& job, RootState& root, std::vector<CellRecord> cells, const cli::SwapRun& run,
                   int ranks, std::size_t rounds) {
  const io::MeshData swapped = mesh_with_cells(std::move(root.rest), std::move(cells), root.models);
  io::validate_mesh_data(swapped, job.out);
  const cli::MeshStats after = stats_of(swapped, job.statistics);
  io::write_mesh(swapped, job.out, root.format);
  if (job.report) cli::write_swap_report(job.report->string(), root.before, after, run, "mpi", "", "soup");
  const std::string where = " on " + std::to_string(ranks) + " ranks, " + std::to_string(rounds) + " rounds";
  std::cout << cli::swap_summary(job.in.string(), job.out.string(), run, where, "rounds") << "\n"
            << quality::format_quality_table(root.before.quality, &after.quality);
}

}  // namespace

int run_mpi_swap(MPI_Comm comm, const MpiSwapJob& job) {
  const int rank = rank_of(comm);
  RootState root;
  Distributed d;
  std::int32_t code = cli::kOk;
  if (rank == kRoot) {
    try {
      read_on_root(job, root, d);
    } catch (...) {
      code = cli::exit_code_of_failure("meshswap-mpi");
    }
  }
  check(MPI_Bcast(&code, 1, MPI_INT32_T, kRoot, comm), "MPI_Bcast");
  if (code != cli::kOk) return code;
  share_coordinates(comm, d);

  std::size_t rounds = 0;
  const cli::SwapRun run = swap_everywhere(comm, job, d, rounds);
  std::vector<CellRecord> cells = gather_to(records_of(d.part), kRoot, comm);
  d.part = {};
  if (rank == kRoot) write_on_root(job, root, std::move(cells), run, size_of(comm), rounds);
  return cli::kOk;
}

}  // namespace meshswap::mpi
