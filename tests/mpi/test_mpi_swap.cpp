// meshswap-mpi under mpirun: the output of every rank count against the serial and threaded
// runs of meshswap swap, read back and checked with the property tests' invariants.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "mesh_invariants.hpp"
#include "random_meshes.hpp"
#include "run_cli.hpp"

namespace meshswap::testing {
namespace {

// mpirun as a user on this machine must call it: as root it needs --allow-run-as-root, and
// more ranks than cores --oversubscribe.
std::string mpirun(int ranks) {
  std::string command = std::string("'") + MESHSWAP_MPIEXEC + "' --oversubscribe";
  if (geteuid() == 0) command += " --allow-run-as-root";
  return command + " -np " + std::to_string(ranks) + " '" + MESHSWAP_MPI_BINARY + "' ";
}

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// A two-region random cube of some 3,000 points (about 18,000 tets), its boundary and the
// interface between its regions classified: ~18 blocks of 1,000 cells.
std::filesystem::path two_region_cube(const TempDir& dir, std::uint64_t seed) {
  const auto file = dir / ("cube" + std::to_string(seed) + ".msh");
  io::MeshData mesh = random_cube_mesh(seed, 2, 3000);
  while (mesh.cell_count() < 6000) mesh = random_cube_mesh(++seed, 2, 3000);
  io::write_mesh(mesh, file);
  return file;
}

using Cell = std::array<std::uint32_t, 4>;
using Facet = std::array<std::uint32_t, 3>;

// The mesh's cells and facets, each sorted, as sorted lists: the same mesh whatever their
// order in the file.
struct CellSets {
  std::vector<double> xyz;
  std::vector<std::pair<Cell, io::ModelRef>> cells;
  std::vector<std::pair<Facet, io::ModelRef>> facets;
  friend bool operator==(const CellSets&, const CellSets&) = default;
};

CellSets cell_sets(const io::MeshData& m) {
  CellSets s{m.xyz, {}, {}};
  for (std::size_t c = 0; c < m.cell_count(); ++c) {
    Cell v{m.cells[4 * c], m.cells[4 * c + 1], m.cells[4 * c + 2], m.cells[4 * c + 3]};
    std::sort(v.begin(), v.end());
    s.cells.emplace_back(v, m.cell_class[c]);
  }
  for (std::size_t f = 0; f < m.facet_count(); ++f) {
    Facet v{m.facets[3 * f], m.facets[3 * f + 1], m.facets[3 * f + 2]};
    std::sort(v.begin(), v.end());
    s.facets.emplace_back(v, m.facet_class[f]);
  }
  std::sort(s.cells.begin(), s.cells.end());
  std::sort(s.facets.begin(), s.facets.end());
  return s;
}

// How many of the job's processes said an error (mpirun adds its own banner about them).
std::size_t times_said(const std::string& err) {
  std::size_t n = 0;
  for (std::size_t at = err.find("meshswap-mpi: "); at != std::string::npos; at = err.find("meshswap-mpi: ", at + 1)) ++n;
  return n;
}

constexpr const char* kPlan = " --criterion delaunay,max-min-sine --patch-cells 1000";

TEST(MpiSwap, OneRankIsTheSerialRunByteForByte) {
  TempDir dir;
  const auto in = two_region_cube(dir, 11);
  const auto serial = dir / "serial.msh", one = dir / "one.msh";
  const CliResult s = run_cli("swap " + quoted(in) + " " + quoted(serial) + " --criterion delaunay,max-min-sine");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const CliResult r =
      run_shell(mpirun(1) + "swap " + quoted(in) + " " + quoted(one) + " --criterion delaunay,max-min-sine");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(one), slurp(serial));
}

TEST(MpiSwap, EveryRankCountGivesTheThreadedRunsCellsInOneFile) {
  TempDir dir;
  const auto in = two_region_cube(dir, 21);
  const auto threaded = dir / "threaded.msh";
  const CliResult t = run_cli("swap " + quoted(in) + " " + quoted(threaded) + kPlan + " --threads 2");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const CellSets expected = cell_sets(io::read_mesh(threaded));
  std::string first_file;
  for (int ranks : {2, 3, 4}) {
    const auto out = dir / ("p" + std::to_string(ranks) + ".msh");
    const CliResult r = run_shell(mpirun(ranks) + "swap " + quoted(in) + " " + quoted(out) + kPlan);
    ASSERT_EQ(r.exit_code, 0) << ranks << " ranks: " << r.err;
    EXPECT_NE(r.out.find("on " + std::to_string(ranks) + " ranks"), std::string::npos) << r.out;
    EXPECT_TRUE(cell_sets(io::read_mesh(out)) == expected) << ranks << " ranks: not the threaded run's cells";
    if (first_file.empty()) first_file = slurp(out);
    EXPECT_EQ(slurp(out), first_file) << ranks << " ranks: not the 2 ranks' file";
  }
}

TEST(MpiSwap, TheSameFileRunAfterRun) {
  TempDir dir;
  const auto in = two_region_cube(dir, 31);
  std::string first;
  for (int run = 0; run < 3; ++run) {
    const auto out = dir / ("run" + std::to_string(run) + ".msh");
    const CliResult r = run_shell(mpirun(3) + "swap " + quoted(in) + " " + quoted(out) + kPlan);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    if (run == 0) first = slurp(out);
    EXPECT_EQ(slurp(out), first) << "run " << run;
  }
}

// The invariants of every swap, the interface and the parts' seams included, and a serial
// pass over the output finds nothing left to swap: no face was left unimproved because it
// lay between two ranks' blocks.
TEST(MpiSwap, TheOutputKeepsEveryInvariantAndASerialPassFindsNothing) {
  TempDir dir;
  for (bool boundary_mutable : {false, true}) {
    const auto in = two_region_cube(dir, boundary_mutable ? 41 : 42);
    const auto out = dir / "out.msh", again = dir / "again.msh";
    const std::string options = std::string(" --criterion max-min-sine --no-attack --patch-cells 1000") +
                                (boundary_mutable ? " --boundary-mutable" : "");
    const CliResult r = run_shell(mpirun(2) + "swap " + quoted(in) + " " + quoted(out) + options);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const io::MeshData before = io::read_mesh(in), after = io::read_mesh(out);
    const MeshInvariants was = invariants_of(before), is = invariants_of(after);
    EXPECT_TRUE(is.problems.empty()) << is.problems.front();
    const auto broken = swap_broke(was, is, !boundary_mutable);
    EXPECT_TRUE(broken.empty()) << broken.front();
    EXPECT_NE(cell_sets(before).cells, cell_sets(after).cells) << "nothing was swapped";
    const CliResult serial = run_cli("swap " + quoted(out) + " " + quoted(again) +
                                     " --criterion max-min-sine --no-attack" +
                                     (boundary_mutable ? " --boundary-mutable" : ""));
    ASSERT_EQ(serial.exit_code, 0) << serial.err;
    EXPECT_NE(serial.out.find(": 0 swaps"), std::string::npos) << serial.out;
  }
}

TEST(MpiSwap, ABadFileIsSaidOnceWithExitCode3AndNoOutput) {
  TempDir dir;
  const auto bad = dir / "bad.msh", out = dir / "out.msh";
  {
    std::ofstream f(bad);
    f << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n";  // truncated
  }
  for (const auto& in : {bad, dir / "missing.msh"}) {
    const CliResult r = run_shell(mpirun(2) + "swap " + quoted(in) + " " + quoted(out));
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find(in.filename().string()), std::string::npos) << r.err;
    EXPECT_EQ(times_said(r.err), 1u) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

TEST(MpiSwap, AMistakenCommandLineIsAUsageError) {
  TempDir dir;
  const auto in = two_region_cube(dir, 51);
  for (const std::string& args : {std::string("swap ") + quoted(in), std::string("swap ") + quoted(in) + " o.msh --linkage glue",
                                  std::string("swap ") + quoted(in) + " o.msh --criterion nonsense", std::string("shuffle")}) {
    const CliResult r = run_shell(mpirun(2) + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(times_said(r.err), 1u) << args << ": " << r.err;
  }
}

// A rank killed while the ranks swap: the job ends with an error, and OUT is not written (nor
// is anything left beside it).
TEST(MpiSwap, ARankKilledMidRunEndsTheJobAndLeavesNoOutput) {
  TempDir dir;
  const auto in = dir / "big.msh", out = dir / "victim-out.msh";
  ASSERT_EQ(run_cli("generate random-cube " + quoted(in) + " --points 40000").exit_code, 0);
  const std::string job = mpirun(2) + "swap " + quoted(in) + " " + quoted(out) +
                          " --criterion delaunay,max-min-sine --no-attack --patch-cells 4000";
  // mpirun's newest child: a rank (mpirun starts the ranks of one machine itself).
  const CliResult r = run_shell(job + " & job=$!; sleep 2; kill -9 $(pgrep -n -P $job); wait $job");
  EXPECT_NE(r.exit_code, 0) << r.out << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << r.out;
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u) << "only the input is left";
}

}  // namespace
}  // namespace meshswap::testing
