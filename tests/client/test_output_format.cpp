// OUT's format: a .msh keeps a .msh input's version (2.x in, 2.2 out) and encoding (binary
// 4.1 in, binary out), --format chooses, a format that does not fit OUT's extension is
// refused before anything is written, and every linkage writes the same file.
#include <gtest/gtest.h>

#include "io/mesh_io.hpp"
#include "run_cli.hpp"

namespace meshswap::testing {
namespace {

std::string first_lines(const std::filesystem::path& file) { return slurp(file).substr(0, 30); }

/// The poor Hole mesh as msh 2.2, written by our 2.2 writer from the generated 4.1 file.
std::filesystem::path hole22(const TempDir& dir) {
  const auto hole41 = dir / "hole41.msh", hole = dir / "hole22.msh";
  EXPECT_EQ(run_cli("generate hole '" + hole41.string() + "'").exit_code, 0);
  io::write_mesh(io::read_mesh(hole41), hole, io::OutputFormat::msh22);
  return hole;
}

TEST(OutputFormat, AMsh22InputGivesAMsh22OutputByDefault) {
  TempDir dir;
  const auto in = hole22(dir), out = dir / "out.msh";
  ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + out.string() + "'").exit_code, 0);
  EXPECT_TRUE(first_lines(out).starts_with("$MeshFormat\n2.2 0 8\n")) << first_lines(out);
  io::ReadReport report;
  const io::MeshData swapped = io::read_mesh(out, &report);
  EXPECT_EQ(report.msh_version, "2.2");
  // The same mesh as the 4.1 output of the same swap.
  const auto out41 = dir / "out41.msh";
  ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + out41.string() + "' --format msh41").exit_code, 0);
  EXPECT_TRUE(first_lines(out41).starts_with("$MeshFormat\n4.1 0 8\n")) << first_lines(out41);
  const io::MeshData same = io::read_mesh(out41);
  EXPECT_EQ(swapped.cells, same.cells);
  EXPECT_EQ(swapped.cell_class, same.cell_class);
  EXPECT_EQ(swapped.facets, same.facets);
  EXPECT_EQ(swapped.facet_class, same.facet_class);
  EXPECT_EQ(swapped.xyz, same.xyz);
}

TEST(OutputFormat, FormatChoosesAndMustFitTheExtension) {
  TempDir dir;
  const auto in = dir / "cube.msh", out = dir / "out.msh", vtk = dir / "out.vtk";
  ASSERT_EQ(run_cli("generate random-cube '" + in.string() + "' --points 30").exit_code, 0);
  ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + out.string() + "'").exit_code, 0);
  EXPECT_TRUE(first_lines(out).starts_with("$MeshFormat\n4.1")) << "a 4.1 input keeps 4.1";
  std::filesystem::remove(out);
  ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + out.string() + "' --format msh22").exit_code, 0);
  EXPECT_TRUE(first_lines(out).starts_with("$MeshFormat\n2.2")) << first_lines(out);
  const CliResult unknown = run_cli("swap '" + in.string() + "' '" + vtk.string() + "' --format stl");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown format 'stl'"), std::string::npos) << unknown.err;
  const CliResult misfit = run_cli("swap '" + in.string() + "' '" + vtk.string() + "' --format msh22");
  EXPECT_EQ(misfit.exit_code, 3);
  EXPECT_NE(misfit.err.find("the format msh22 does not fit the extension '.vtk'"), std::string::npos) << misfit.err;
  EXPECT_FALSE(std::filesystem::exists(vtk));
}

TEST(OutputFormat, ABinaryMsh41InputGivesABinaryOutputAndEveryLinkageTheSameFile) {
  // Binary in, binary out (as the input was), the same mesh as the text output of the same
  // swap; and the same bytes by every linkage.
  TempDir dir;
  const auto text_in = dir / "cube.msh", in = dir / "cube-binary.msh", native = dir / "native.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + text_in.string() + "' --points 300").exit_code, 0);
  io::write_mesh(io::read_mesh(text_in), in, io::OutputFormat::msh41_binary);
  ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + native.string() + "'").exit_code, 0);
  EXPECT_TRUE(first_lines(native).starts_with("$MeshFormat\n4.1 1 8\n")) << first_lines(native);
  const auto text = dir / "text.msh";
  ASSERT_EQ(run_cli("swap '" + text_in.string() + "' '" + text.string() + "'").exit_code, 0);
  EXPECT_TRUE(first_lines(text).starts_with("$MeshFormat\n4.1 0 8\n")) << first_lines(text);
  const io::MeshData from_binary = io::read_mesh(native), from_text = io::read_mesh(text);
  EXPECT_EQ(from_binary.cells, from_text.cells);
  EXPECT_EQ(from_binary.facets, from_text.facets);
  EXPECT_EQ(from_binary.facet_class, from_text.facet_class);
  EXPECT_EQ(from_binary.xyz, from_text.xyz);
  for (const char* way : {"--linkage bypass", "--linkage glue", "--linkage remote --spawn-server"}) {
    const auto out = dir / "other.msh";
    const CliResult r = run_cli("swap '" + in.string() + "' '" + out.string() + "' " + way);
    ASSERT_EQ(r.exit_code, 0) << way << ": " << r.err;
    EXPECT_TRUE(slurp(out) == slurp(native)) << way << " differs from native";
  }
  const auto chosen = dir / "chosen.msh";
  ASSERT_EQ(run_cli("swap '" + text_in.string() + "' '" + chosen.string() + "' --format msh41-binary").exit_code, 0);
  EXPECT_TRUE(slurp(chosen) == slurp(native)) << "--format msh41-binary writes what a binary input gives";
}

TEST(OutputFormat, EveryLinkageWritesTheSameMsh22File) {
  TempDir dir;
  const auto in = hole22(dir), native = dir / "native.msh";
  ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + native.string() + "'").exit_code, 0);
  for (const char* way : {"--linkage bypass", "--linkage glue", "--linkage remote --spawn-server"}) {
    const auto out = dir / "other.msh";
    const CliResult r = run_cli("swap '" + in.string() + "' '" + out.string() + "' " + way);
    ASSERT_EQ(r.exit_code, 0) << way << ": " << r.err;
    EXPECT_TRUE(slurp(out) == slurp(native)) << way << " differs from native";
  }
}

}  // namespace
}  // namespace meshswap::testing
