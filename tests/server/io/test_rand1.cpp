// The paper's Rand1 mesh (GRUMMP's random cube [-1,1]^3), read from $MESHSWAP_SHARED_DATA.
// Expected values come from parsing the file here, independently of the reader.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {

std::filesystem::path rand1_path() {
  const char* dir = std::getenv("MESHSWAP_SHARED_DATA");
  return dir ? std::filesystem::path(dir) / "rand1.vtk" : std::filesystem::path();
}

/// POINTS and CELLS of a legacy ASCII VTK file of tets, parsed with iostreams.
MeshData parse_vtk_tets(const std::filesystem::path& file) {
  std::ifstream in(file);
  MeshData m;
  m.dim = 3;
  std::string word;
  while (in >> word) {
    if (word == "POINTS") {
      std::size_t n = 0;
      in >> n >> word;
      m.xyz.resize(3 * n);
      for (auto& x : m.xyz) in >> x;
    } else if (word == "CELLS") {
      std::size_t n = 0, size = 0, k = 0;
      in >> n >> size;
      m.cells.resize(4 * n);
      for (std::size_t c = 0; c < n; ++c) {
        in >> k;
        for (std::size_t j = 0; j < 4; ++j) in >> m.cells[4 * c + j];
      }
    }
  }
  return m;
}

class IoRand1 : public ::testing::Test {
 protected:
  void SetUp() override {
    if (rand1_path().empty() || !std::filesystem::exists(rand1_path()))
      GTEST_SKIP() << "rand1.vtk not found (set MESHSWAP_SHARED_DATA to the folder holding it)";
  }
};

TEST_F(IoRand1, CountsCoordinatesAndOrientation) {
  ReadReport report;
  const MeshData m = read_mesh(rand1_path(), &report);
  const MeshData raw = parse_vtk_tets(rand1_path());
  EXPECT_EQ(m.dim, 3);
  EXPECT_EQ(m.vertex_count(), 1086u);
  EXPECT_EQ(m.cell_count(), 5104u);
  EXPECT_EQ(m.xyz, raw.xyz);
  std::size_t inverted = 0;
  for (std::size_t c = 0; c < raw.cell_count(); ++c) {
    const bool negative = test::signed_measure(raw, c) < 0;
    inverted += negative;
    const std::uint32_t* r = &raw.cells[4 * c];
    const std::uint32_t expected[4] = {r[0], r[1], negative ? r[3] : r[2], negative ? r[2] : r[3]};
    for (int k = 0; k < 4; ++k) ASSERT_EQ(m.cells[4 * c + k], expected[k]) << "cell " << c;
    EXPECT_GT(test::signed_measure(m, c), 0) << "cell " << c;
  }
  EXPECT_EQ(report.reoriented_cells, inverted);
  EXPECT_EQ(report.all_reoriented, inverted == m.cell_count());
}

TEST_F(IoRand1, BoundaryIsInferredAsTheCubesSixFaces) {
  ReadReport report;
  const MeshData m = read_mesh(rand1_path(), &report);
  EXPECT_TRUE(report.classification_inferred);
  EXPECT_EQ(report.inferred_model_faces, 6u);
  auto count = [&](int dim) {
    return std::count_if(m.model.begin(), m.model.end(), [&](const ModelEntity& e) { return e.ref.dim == dim; });
  };
  EXPECT_EQ(count(3), 1);
  EXPECT_EQ(count(2), 6);
  EXPECT_EQ(count(1), 12);
  EXPECT_EQ(count(0), 8);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    int on_sides = 0;
    for (int a = 0; a < 3; ++a) on_sides += std::abs(m.xyz[3 * v + a]) == 1.0;
    EXPECT_EQ(m.vertex_class[v].dim, 3 - on_sides) << "vertex " << v;
  }
}

TEST_F(IoRand1, MshRoundTripIsExact) {
  test::ScratchDir dir;
  const MeshData m = read_mesh(rand1_path());
  write_mesh(m, dir / "rand1.msh");
  test::expect_same_mesh(m, read_mesh(dir / "rand1.msh"));
}

}  // namespace
}  // namespace meshswap::io
