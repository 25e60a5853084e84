// meshswap-mpi: `meshswap swap` on the ranks of an MPI job (mpirun -np P meshswap-mpi swap IN
// OUT [options]). One rank runs meshswap swap itself; more swap the mesh by distributed rounds
// of patches (mpi_swap.hpp). Every error gets meshswap's message and exit code; an error on
// one rank after the swap has begun ends the whole job (MPI_Abort) with that code.
#include <mpi.h>

#include <iostream>
#include <optional>
#include <string>

#include "cli_args.hpp"
#include "commands.hpp"
#include "failure.hpp"
#include "mesh_stats.hpp"
#include "mpi_comm.hpp"
#include "mpi_swap.hpp"
#include "part_input.hpp"
#include "support/huge_page_heap.hpp"
#include "swap_options.hpp"

namespace {

constexpr const char* kHelp = R"(usage: mpirun -np P meshswap-mpi swap IN OUT [--criterion C[,C...]] [--no-recursion]
                            [--no-edge-swap] [--boundary-mutable] [--max-edge-ring N]
                            [--no-attack] [--only-worse-than DEG] [--time-limit SECONDS]
                            [--block-faces N] [--threads N|all] [--patch-cells N]
                            [--format F] [--stats basic|full] [--report FILE.json]
                            [--progress] [--split-output]
       mpirun -np P meshswap-mpi split IN OUT.msh

meshswap swap on P ranks of an MPI job: the same swaps, options and output cells as
`meshswap swap IN OUT --threads N` with the same --patch-cells (see meshswap swap --help).
Rank 0 reads IN; each round cuts the mesh's box into blocks of about --patch-cells tets
(default: about 16 blocks a thread of each rank, 32768 to 262144 tets each, larger than
meshswap swap's 32768), Zoltan's HSFC gives each block to a rank, the blocks' cells move there
(Zoltan_Migrate) and every rank swaps its blocks as patches, on --threads threads of its own;
the blocks' seams move from round to round until no face anywhere (the ranks' interfaces and
the boundary included) is left to try. Rank 0 then gathers the cells and writes OUT, its
cells in the order of their vertices: the same file for any P > 1. With P = 1 it is
`meshswap swap` itself (every option of it, the same file byte for byte).

Partitioned meshes, as gmsh splits one (gmsh in.msh -part N -part_split -save_all -o
NAME.msh writes NAME_1.msh ... NAME_N.msh, .msh 4.1): IN = NAME.msh where NAME.msh is not
there and NAME_1.msh is reads the N parts, rank r the parts r+1, r+1+P, ... (N need not be P);
only the mesh's boundary passes through rank 0. It swaps as the single file of the same mesh
(the same node and element tags) would.
--split-output: OUT = NAME.msh writes NAME_1.msh ... NAME_P.msh, rank r its own cells as part
  r+1 (gmsh's partitioned .msh 4.1, read back by meshswap-mpi and gmsh); nothing is in place
  until every part is written. Not with --stats full (it needs the whole mesh on one rank).

--progress: a line on stderr for each round (tets in play, swaps so far, seconds).

--report: meshswap swap's JSON report, its linkage "mpi".

mpirun -np P meshswap-mpi split IN OUT.msh: no swap; IN (a file or parts) written as P parts
  OUT_1.msh ... OUT_P.msh, the cells cut by Zoltan's HSFC (as --split-output cuts them): to
  make the parts of a mesh too large for gmsh to split, or to read it faster next time.

Open MPI as root needs mpirun --allow-run-as-root; more ranks than cores need --oversubscribe.

exit codes: 0 ok, 1 internal error or a rank lost, 2 usage, 3 bad input
)";

using namespace meshswap;

cli::ParsedArgs parse(int argc, char** argv) {
  std::vector<cli::OptionSpec> options = cli::swap_plan_options();
  options.insert(options.end(), {{"format", true}, {"stats", true}, {"report", true}, {"progress", false}, {"split-output", false},
                                {"help", false}});
  return cli::ParsedArgs(argc, argv, 2, options);
}

mpi::MpiSwapJob job_of(const cli::ParsedArgs& args) {
  args.expect_positional(2, "IN and OUT (see meshswap-mpi swap --help)");
  mpi::MpiSwapJob job;
  job.in = args.positional()[0];
  job.out = args.positional()[1];
  job.plan = cli::swap_plan_of(args);
  if (auto name = args.value("format")) {
    job.format = io::parse_output_format(*name);
    if (!job.format) throw cli::UsageError("unknown format '" + *name + "' (" + io::output_format_names() + ")");
  }
  job.statistics = cli::statistics_option(args);
  if (auto report = args.value("report")) job.report = *report;
  job.progress = args.has("progress");
  job.split_output = args.has("split-output");
  const bool partitioned = mpi::names_partitioned_mesh(job.in);
  if ((job.split_output || partitioned) && job.statistics == quality::Statistics::full)
    throw cli::UsageError("--stats full needs the whole mesh on one rank: not with partitioned meshes");
  return job;
}

// split IN OUT: the mesh written as P parts, no swap.
mpi::MpiSwapJob split_job_of(const cli::ParsedArgs& args) {
  args.expect_positional(2, "IN and OUT (see meshswap-mpi --help)");
  mpi::MpiSwapJob job;
  job.in = args.positional()[0];
  job.out = args.positional()[1];
  job.plan.criteria.clear();
  job.split_output = true;
  return job;
}

// One rank on single files is meshswap swap itself (every option of it, the same file); a
// partitioned mesh in or out takes the ranks' way even on one.
bool wants_partitioned_run(int argc, char** argv) {
  try {
    const cli::ParsedArgs args = parse(argc, argv);
    return args.positional().size() == 2 && (args.has("split-output") || mpi::names_partitioned_mesh(args.positional()[0]));
  } catch (...) {
    return false;  // meshswap swap says what is wrong
  }
}

// Everything before the swap: the command and its options, which every rank reads alike (so
// each fails alike, and rank 0 alone says why).
int run(int argc, char** argv, MPI_Comm comm) {
  const int rank = mpi::rank_of(comm);
  const bool speaks = rank == 0;
  std::optional<mpi::MpiSwapJob> job;
  try {
    if (argc >= 2 && std::string(argv[1]) == "split") {
      const cli::ParsedArgs args(argc, argv, 2, {{"help", false}});
      if (args.has("help")) {
        if (speaks) std::cout << kHelp;
        return cli::kOk;
      }
      job = split_job_of(args);
    } else if (argc < 2 || std::string(argv[1]) != "swap") {
      if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
        if (speaks) std::cout << kHelp;
        return cli::kOk;
      }
      throw cli::UsageError(argc < 2 ? "a command is needed: meshswap-mpi swap IN OUT (see --help)"
                                     : "unknown command '" + std::string(argv[1]) + "' (meshswap-mpi swap or split)");
    } else {
      if (mpi::size_of(comm) == 1 && !wants_partitioned_run(argc, argv)) return cli::run_swap(argc, argv);
      const cli::ParsedArgs args = parse(argc, argv);
      if (args.has("help")) {
        if (speaks) std::cout << kHelp;
        return cli::kOk;
      }
      job = job_of(args);
    }
  } catch (...) {
    return cli::exit_code_of_failure("meshswap-mpi", speaks);
  }
  return mpi::run_mpi_swap(comm, *job);
}

}  // namespace

int main(int argc, char** argv) {
  swap::use_huge_page_heap();
  if (MPI_Init(&argc, &argv) != MPI_SUCCESS) {
    std::cerr << "meshswap-mpi: MPI_Init failed\n";
    return cli::kInternalError;
  }
  int code = cli::kOk;
  try {
    code = run(argc, argv, MPI_COMM_WORLD);
  } catch (...) {
    code = cli::exit_code_of_failure("meshswap-mpi");
    MPI_Abort(MPI_COMM_WORLD, code == cli::kOk ? cli::kInternalError : code);
  }
  MPI_Finalize();
  return code;
}
