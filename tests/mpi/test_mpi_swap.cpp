// meshswap-mpi under mpirun: the output of every rank count against the serial and threaded
// runs of meshswap swap, read back and checked with the property tests' invariants.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "io/msh_parts.hpp"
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
  CellSets s{{m.xyz.begin(), m.xyz.end()}, {}, {}};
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
  for (const std::string split : {"", " --split-output"}) {
    const std::string job = mpirun(2) + "swap " + quoted(in) + " " + quoted(out) +
                            " --criterion delaunay,max-min-sine --no-attack --patch-cells 4000" + split;
    // mpirun's newest child: a rank (mpirun starts the ranks of one machine itself).
    const CliResult r = run_shell(job + " & job=$!; sleep 2; kill -9 $(pgrep -n -P $job); wait $job");
    EXPECT_NE(r.exit_code, 0) << r.out << r.err;
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
    EXPECT_EQ(files, 1u) << "only the input is left" << split;
  }
}

// The parts of `in` as gmsh splits a mesh, as a user would: NAME_1.msh ... NAME_parts.msh.
std::filesystem::path split_by_gmsh(const std::filesystem::path& in, int parts, const std::filesystem::path& whole,
                                    bool binary = false) {
  const CliResult r = run_shell("gmsh " + quoted(in) + " -part " + std::to_string(parts) + " -part_split -save_all" +
                                (binary ? " -bin" : "") + " -format msh41 -o " + quoted(whole) + " -save");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  return whole;
}

std::size_t tets_in(const io::MshPart& part) { return part.cells.tags.size(); }

// `in` as gmsh writes it, unpartitioned (gmsh prints coordinates with 16 digits, which
// moves some by an ulp: the parts are to be compared with this file, not with `in`).
std::filesystem::path saved_by_gmsh(const std::filesystem::path& in, const std::filesystem::path& out) {
  const CliResult r = run_shell("gmsh " + quoted(in) + " -save_all -format msh41 -o " + quoted(out) + " -save");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  return out;
}

// A mesh read from the parts gmsh split it into swaps as the single file of the same mesh
// does: the same cells and facets, for parts spread over fewer or as many ranks. (Not the
// same file: where gmsh makes entities for the seams between its parts, it puts a model
// vertex's node that lies on a seam on a piece of a model face, so that vertex's
// classification is not the single file's.)
TEST(MpiSwapPartitioned, GmshsPartsGiveTheSingleFilesCells) {
  TempDir dir;
  const auto ours = two_region_cube(dir, 61);
  for (const bool binary : {false, true}) {
    // gmsh's binary parts hold our coordinates exactly, its ASCII ones to 16 digits.
    const auto in = binary ? ours : saved_by_gmsh(ours, dir / "whole.msh");
    const auto whole = split_by_gmsh(ours, 4, dir / (binary ? "binary.msh" : "split.msh"), binary);
    ASSERT_TRUE(std::filesystem::exists(io::part_file(whole, 4)));
    ASSERT_FALSE(std::filesystem::exists(whole));
    for (int ranks : {2, 3, 4}) {
      const auto from_file = dir / "from_file.msh", from_parts = dir / "from_parts.msh";
      const CliResult f = run_shell(mpirun(ranks) + "swap " + quoted(in) + " " + quoted(from_file) + kPlan);
      ASSERT_EQ(f.exit_code, 0) << f.err;
      const CliResult p = run_shell(mpirun(ranks) + "swap " + quoted(whole) + " " + quoted(from_parts) + kPlan);
      ASSERT_EQ(p.exit_code, 0) << p.err;
      EXPECT_TRUE(cell_sets(io::read_mesh(from_parts)) == cell_sets(io::read_mesh(from_file)))
          << ranks << " ranks" << (binary ? ", binary" : "");
    }
  }
}

// --split-output: one part a rank, that gmsh reads part by part and merged into one mesh,
// and that meshswap-mpi reads back as the mesh a single output holds.
TEST(MpiSwapPartitioned, SplitOutputIsTheSameMeshInParts) {
  TempDir dir;
  const auto in = two_region_cube(dir, 71);
  const auto single = dir / "single.msh", parts = dir / "parts.msh", back = dir / "back.msh";
  // One criterion, so that swapping the output again swaps nothing.
  const std::string plan = " --criterion max-min-sine --no-attack --patch-cells 1000";
  ASSERT_EQ(run_shell(mpirun(3) + "swap " + quoted(in) + " " + quoted(single) + plan).exit_code, 0);
  const CliResult r = run_shell(mpirun(3) + "swap " + quoted(in) + " " + quoted(parts) + plan + " --split-output");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(parts));
  EXPECT_FALSE(std::filesystem::exists(io::part_file(parts, 4)));
  const io::MeshData expected = io::read_mesh(single);
  std::size_t tets = 0;
  for (std::size_t k = 1; k <= 3; ++k) {
    const io::MshPart part = io::read_msh_part(io::part_file(parts, k));  // gmsh reads it
    EXPECT_EQ(part.parts, 3u);
    EXPECT_GT(tets_in(part), 0u) << "part " << k << " holds no cell";
    EXPECT_EQ(part.model.size(), expected.model.size());
    tets += tets_in(part);
  }
  EXPECT_EQ(tets, expected.cell_count());
  // gmsh merges the parts into one partitioned file, with the same cells and regions.
  const auto merged = dir / "merged.msh";
  const CliResult m = run_shell("gmsh " + quoted(io::part_file(parts, 1)) + " " + quoted(io::part_file(parts, 2)) + " " +
                                quoted(io::part_file(parts, 3)) + " -save_all -format msh41 -o " + quoted(merged) + " -save");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ((m.out + m.err).find("rror"), std::string::npos) << m.out << m.err;
  EXPECT_EQ((m.out + m.err).find("arning"), std::string::npos) << m.out << m.err;
  const io::MshPart all = io::read_msh_part(merged);
  std::vector<std::pair<Cell, io::ModelRef>> merged_cells;
  for (std::size_t c = 0; c < all.cells.tags.size(); ++c) {
    Cell v{};
    for (std::size_t j = 0; j < 4; ++j) v[j] = static_cast<std::uint32_t>(all.cells.nodes[4 * c + j] - 1);  // tag = vertex + 1
    std::sort(v.begin(), v.end());
    merged_cells.emplace_back(v, all.cells.classes[c]);
  }
  std::sort(merged_cells.begin(), merged_cells.end());
  EXPECT_TRUE(merged_cells == cell_sets(expected).cells);
  for (int ranks : {1, 2}) {
    const CliResult b = run_shell(mpirun(ranks) + "swap " + quoted(parts) + " " + quoted(back) + plan);
    ASSERT_EQ(b.exit_code, 0) << b.err;
    EXPECT_NE(b.out.find(": 0 swaps"), std::string::npos) << b.out;
    const io::MeshData read_back = io::read_mesh(back);
    EXPECT_TRUE(cell_sets(read_back) == cell_sets(expected)) << ranks << " ranks";
    EXPECT_TRUE(read_back.vertex_class == expected.vertex_class) << ranks << " ranks";
  }
}

// meshswap-mpi split: the mesh in parts as it was (its cells' tags kept), which swap as the
// single file does, byte for byte, on any number of ranks.
TEST(MpiSwapPartitioned, SplitPartsSwapAsTheFileByteForByte) {
  TempDir dir;
  const auto in = two_region_cube(dir, 111);
  const auto parts = dir / "parts.msh";
  const CliResult s = run_shell(mpirun(3) + "split " + quoted(in) + " " + quoted(parts));
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("tets in 3 parts"), std::string::npos) << s.out;
  for (int ranks : {1, 2, 4}) {
    const auto from_file = dir / "from_file.msh", from_parts = dir / "from_parts.msh";
    ASSERT_EQ(run_shell(mpirun(std::max(ranks, 2)) + "swap " + quoted(in) + " " + quoted(from_file) + kPlan).exit_code, 0);
    const CliResult p = run_shell(mpirun(ranks) + "swap " + quoted(parts) + " " + quoted(from_parts) + kPlan);
    ASSERT_EQ(p.exit_code, 0) << p.err;
    EXPECT_TRUE(slurp(from_parts) == slurp(from_file)) << ranks << " ranks";
  }
}

TEST(MpiSwapPartitioned, AMissingOrBadPartIsSaidOnceWithExitCode3AndNoOutput) {
  TempDir dir;
  const auto in = two_region_cube(dir, 81);
  const auto whole = split_by_gmsh(in, 3, dir / "split.msh");
  const auto out = dir / "out.msh";
  const auto second = io::part_file(whole, 2), third = io::part_file(whole, 3);
  const std::string text = slurp(third);
  {
    std::ofstream f(third, std::ios::trunc);
    f << text.substr(0, text.size() / 2);  // truncated
  }
  std::filesystem::remove(second);
  const CliResult alone = run_cli("stats " + quoted(io::part_file(whole, 1)));  // one part is not a mesh
  EXPECT_EQ(alone.exit_code, 3) << alone.err;
  EXPECT_NE(alone.err.find("a partitioned mesh"), std::string::npos) << alone.err;
  for (const auto& [ranks, named] : {std::pair(2, third), std::pair(3, second), std::pair(1, second)}) {
    const CliResult r = run_shell(mpirun(ranks) + "swap " + quoted(whole) + " " + quoted(out) + " --split-output");
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find(named.filename().string()), std::string::npos) << ranks << " ranks: " << r.err;
    EXPECT_EQ(times_said(r.err), 1u) << r.err;
    EXPECT_FALSE(std::filesystem::exists(io::part_file(out, 1)));
  }
}

// What only the whole mesh shows (no part is checked alone): a cell given twice.
TEST(MpiSwapPartitioned, ACellGivenTwiceIsAnErrorOfTheMesh) {
  TempDir dir;
  const auto in = two_region_cube(dir, 91);
  const auto whole = split_by_gmsh(in, 2, dir / "split.msh");
  const io::MshPart second = io::read_msh_part(io::part_file(whole, 2));
  ASSERT_FALSE(second.cells.tags.empty());
  // Part 2 gets its first tet again, under a new tag, in a block of its own on the entity of
  // its first tet block.
  std::string text = slurp(io::part_file(whole, 2));
  const auto elements = text.find("$Elements\n") + 10;
  const auto end = text.find("$EndElements");
  std::istringstream section(text.substr(elements, end - elements));
  std::size_t blocks = 0, count = 0, lowest = 0, highest = 0;
  section >> blocks >> count >> lowest >> highest;
  int entity = 0;
  for (std::size_t b = 0; b < blocks && entity == 0; ++b) {
    int dim = 0, tag = 0, type = 0;
    std::size_t n = 0;
    section >> dim >> tag >> type >> n;
    if (type == 4) entity = tag;
    std::string line;
    std::getline(section, line);
    for (std::size_t k = 0; k < n; ++k) std::getline(section, line);
  }
  ASSERT_NE(entity, 0);
  const auto& n = second.cells.nodes;
  const std::string duplicate = "3 " + std::to_string(entity) + " 4 1\n99999999 " + std::to_string(n[0]) + " " +
                                std::to_string(n[1]) + " " + std::to_string(n[2]) + " " + std::to_string(n[3]) + "\n";
  text.insert(end, duplicate);
  const auto line_end = text.find('\n', elements);
  text.replace(elements, line_end - elements, std::to_string(blocks + 1) + " " + std::to_string(count + 1) + " " +
                                                  std::to_string(lowest) + " 99999999");
  std::ofstream(io::part_file(whole, 2), std::ios::trunc) << text;
  const auto out = dir / "out.msh";
  const CliResult r = run_shell(mpirun(2) + "swap " + quoted(whole) + " " + quoted(out));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("split.msh: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("99999999"), std::string::npos) << r.err;  // the cell given twice, by its tag
  EXPECT_EQ(times_said(r.err), 1u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(MpiSwapPartitioned, SplitOutputTakesOnlyMshAndBasicStatistics) {
  TempDir dir;
  const auto in = two_region_cube(dir, 101);
  for (const std::string& args : {" " + quoted(dir / "o.vtk") + " --split-output",
                                  " " + quoted(dir / "o.msh") + " --split-output --format msh22",
                                  " " + quoted(dir / "o.msh") + " --split-output --stats full"}) {
    const CliResult r = run_shell(mpirun(2) + "swap " + quoted(in) + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(times_said(r.err), 1u) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace meshswap::testing
