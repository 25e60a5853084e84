#include "mpi_swap.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>

#include "cell_record.hpp"
#include "collective_step.hpp"
#include "commands.hpp"
#include "distributed_rounds.hpp"
#include "face_check.hpp"
#include "failure.hpp"
#include "io/msh_parts.hpp"
#include "mesh_loading.hpp"
#include "mesh_rest.hpp"
#include "mesh_soup.hpp"
#include "mpi_comm.hpp"
#include "part_input.hpp"
#include "part_output.hpp"
#include "plan_runner.hpp"
#include "quality/table.hpp"
#include "rank_quality.hpp"
#include "swap_options.hpp"
#include "swap_report.hpp"
#include "zoltan_parts.hpp"

namespace meshswap::mpi {

namespace {

constexpr int kRoot = 0;
constexpr std::uint64_t kLeastCellsPerPatch = std::uint64_t{1} << 15;
constexpr std::uint64_t kMostCellsPerPatch = std::uint64_t{1} << 18;

// What rank 0 holds from reading to writing: the quality before, OUT's format.
struct RootState {
  cli::MeshStats before{};
  io::OutputFormat format = io::OutputFormat::by_extension;
};

// Every rank: the rest of the mesh and the soup's coordinates, models, box and its part.
struct Distributed {
  io::MeshData rest;
  std::vector<std::array<double, 3>> coords;
  std::vector<io::ModelRef> models;
  swap::TetSoup part;
  swap::PatchBox box{};
};

cli::MeshStats counts_of(const io::MeshData& rest, std::uint64_t cells, std::uint64_t facets) {
  cli::MeshStats s;
  s.dim = 3;
  s.vertices = rest.vertex_count();
  s.facets = facets;
  s.cells = cells;
  return s;
}

// The counts and quality of a report (regions and model faces are not counted).
cli::MeshStats stats_of(const io::MeshData& mesh, quality::Statistics statistics) {
  cli::MeshStats s = counts_of(mesh, mesh.cell_count(), mesh.facet_count());
  s.quality = quality::summarize_quality(mesh.dim, mesh.xyz, mesh.cells, statistics);
  return s;
}

void read_on_root(const MpiSwapJob& job, RootState& root, RankMesh& mesh) {
  io::ReadReport report;
  mesh.rest = io::read_mesh(job.in, &report);
  std::cerr << cli::describe_read_report(job.in, report);
  if (mesh.rest.dim != 3) {
    throw io::MeshFileError(job.in, "meshswap-mpi swaps tetrahedral meshes and this one is 2D (meshswap swap swaps it)");
  }
  root.format = job.format.value_or(cli::default_output_format(job.out, report));
  mesh.cells = std::move(mesh.rest.cells);
  mesh.classes = std::move(mesh.rest.cell_class);
  mesh.rest.cells = {};
  mesh.rest.cell_class = {};
}

void check_outputs(const MpiSwapJob& job) {
  if (job.split_output) {
    if (job.out.extension() != ".msh" || (job.format && *job.format != io::OutputFormat::msh41))
      throw cli::UsageError("--split-output writes .msh 4.1 parts: OUT is a .msh file, --format msh41 if any");
  } else {
    io::check_output_format(job.out, job.format.value_or(io::OutputFormat::by_extension));
  }
  if (job.report) cli::check_report_path(*job.report);
}

// The mesh read (rank 0 from one file, every rank from its parts) as every rank's share of
// the soup.
int read_everywhere(MPI_Comm comm, const MpiSwapJob& job, bool partitioned, RootState& root, Distributed& d) {
  const bool on_root = rank_of(comm) == kRoot;
  if (int code = collectively(comm, "meshswap-mpi", [&] {
        if (on_root) check_outputs(job);
      }))
    return code;
  RankMesh mesh;
  if (partitioned) {
    if (int code = read_partitioned_mesh(comm, job.in, mesh)) return code;
    if (on_root && mesh.reoriented > 0)
      std::cerr << job.in.string() << ": re-oriented " << mesh.reoriented << " inverted cells\n";
    root.format = io::OutputFormat::msh41;
  } else {
    if (int code = collectively(comm, "meshswap-mpi", [&] {
          if (on_root) read_on_root(job, root, mesh);
        }))
      return code;
    broadcast_mesh_rest(mesh.rest, kRoot, comm);
  }
  d.rest = std::move(mesh.rest);
  d.models = soup_models(d.rest);
  d.part = soup_of_cells(d.rest, mesh.cells, mesh.classes, partitioned ? &mesh.ids : nullptr, d.models);
  d.coords.resize(d.rest.vertex_count());
  for (std::size_t v = 0; v < d.coords.size(); ++v) d.coords[v] = {d.rest.xyz[3 * v], d.rest.xyz[3 * v + 1], d.rest.xyz[3 * v + 2]};
  d.part.coords = d.coords;
  d.box = swap::box_of(d.part);
  all_reduce_box(d.box, comm);
  if (partitioned) return check_faces(comm, job.in, d.part, d.rest.facets);
  return cli::kOk;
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

std::string where_of(int ranks, std::size_t rounds) {
  return " on " + std::to_string(ranks) + " ranks, " + std::to_string(rounds) + " rounds";
}

void write_on_root(const MpiSwapJob& job, RootState& root, io::MeshData rest, const std::vector<io::ModelRef>& models,
                   std::vector<CellRecord> cells, const cli::SwapRun& run, int ranks, std::size_t rounds) {
  const io::MeshData swapped = mesh_with_cells(std::move(rest), std::move(cells), models);
  io::validate_mesh_data(swapped, job.out);
  const cli::MeshStats after = stats_of(swapped, job.statistics);
  io::write_mesh(swapped, job.out, root.format);
  if (job.report) cli::write_swap_report(job.report->string(), root.before, after, run, "mpi", "", "soup");
  std::cout << cli::swap_summary(job.in.string(), job.out.string(), run, where_of(ranks, rounds), "rounds") << "\n"
            << quality::format_quality_table(root.before.quality, &after.quality);
}

// --split-output: the cells spread by HSFC, one part a rank; every rank checks its cells'
// faces with the others' and writes its part.
int write_parts(MPI_Comm comm, const MpiSwapJob& job, const RootState& root, Distributed& d, const cli::SwapRun& run,
                std::size_t rounds, bool partitioned) {
  migrate_cells(comm, d.part, cell_owners(comm, d.part));  // the rounds leave rank 0 the most
  const SoupFacets facets = facets_of_soup(comm, d.rest, d.part, d.models);
  if (int code = check_faces(comm, job.out, d.part, facets.vertices)) return code;
  const std::uint64_t cells = all_reduce<std::uint64_t>(d.part.cell_count(), MPI_SUM, comm);
  cli::MeshStats after = counts_of(d.rest, cells, facets.classes.size());
  if (job.swaps()) after.quality = quality_over_ranks(comm, d.rest.xyz, d.part, job.statistics);
  // Not swapped: the cells' ids are their tags (parts) or places (a file: tag - 1).
  const auto tags_from_ids = job.swaps() ? std::nullopt : std::optional<std::uint64_t>(partitioned ? 0 : 1);
  if (int code = write_partitioned_mesh(comm, job.out, d.rest, d.part, d.models, facets, tags_from_ids)) return code;
  if (rank_of(comm) != kRoot) return cli::kOk;
  if (job.report) cli::write_swap_report(job.report->string(), root.before, after, run, "mpi", "", "soup");
  const int ranks = size_of(comm);
  const std::string out = io::part_file(job.out, 1).string() + (ranks > 1 ? " ... " + io::part_file(job.out, static_cast<std::size_t>(ranks)).filename().string() : "");
  if (!job.swaps()) {
    std::cout << job.in.string() << " -> " << out << ": " << cells << " tets in " << ranks << " parts\n";
    return cli::kOk;
  }
  std::cout << cli::swap_summary(job.in.string(), out, run, where_of(ranks, rounds), "rounds") << "\n"
            << quality::format_quality_table(root.before.quality, &after.quality);
  return cli::kOk;
}

}  // namespace

int run_mpi_swap(MPI_Comm comm, const MpiSwapJob& job) {
  const int rank = rank_of(comm);
  std::int32_t partitioned = rank == kRoot && names_partitioned_mesh(job.in);
  check(MPI_Bcast(&partitioned, 1, MPI_INT32_T, kRoot, comm), "MPI_Bcast");
  RootState root;
  Distributed d;
  if (int code = read_everywhere(comm, job, partitioned != 0, root, d)) return code;
  const std::uint64_t cells = all_reduce<std::uint64_t>(d.part.cell_count(), MPI_SUM, comm);
  root.before = counts_of(d.rest, cells, d.rest.facet_count());
  if (job.swaps()) root.before.quality = quality_over_ranks(comm, d.rest.xyz, d.part, job.statistics);

  std::size_t rounds = 0;
  const cli::SwapRun run = swap_everywhere(comm, job, d, rounds);
  if (job.split_output) return write_parts(comm, job, root, d, run, rounds, partitioned != 0);
  std::vector<CellRecord> records = gather_to(records_of(d.part), kRoot, comm);
  d.part = {};
  if (rank == kRoot) write_on_root(job, root, std::move(d.rest), d.models, std::move(records), run, size_of(comm), rounds);
  return cli::kOk;
}

}  // namespace meshswap::mpi
