// Every prefix of a small valid file, in every format read: refused with a MeshFileError that
// names the file, or (a prefix that is itself a complete file, e.g. cut only in trailing
// whitespace) read as the very same mesh. Never a shorter mesh, never another exception.
#include <gmsh.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>

#include "io/gmsh_session.hpp"
#include "io/mesh_io.hpp"
#include "io_test_support.hpp"
#include "vtk51_writer.hpp"

namespace meshswap::io {
namespace {

/// Offsets tried in a file of `size` bytes: all of them up to `cap`, then `spread` + 1 more
/// spaced evenly to the last.
std::vector<std::size_t> offsets(std::size_t size, std::size_t cap = 2000, std::size_t spread = 300) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < size && k < cap; ++k) out.push_back(k);
  if (size > cap)
    for (std::size_t i = 0; i <= spread; ++i) out.push_back(cap + (size - 1 - cap) * i / spread);
  return out;
}

bool only_whitespace(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; });
}

/// A reason without its numbers and quoted or line-specific parts, to group the messages.
std::string reason_kind(const std::string& reason) {
  std::string kind;
  for (const char c : reason) {
    if (c == '\'' || c == '(' || c == ':') break;
    if (c < '0' || c > '9') kind += c;
  }
  return kind;
}

class IoTruncation : public ::testing::Test {
 protected:
  /// Cuts `file` at every offset from offsets() and reads each prefix (as dir/cut<ext>).
  /// `whitespace_only`: an accepted prefix must have lost nothing but whitespace.
  void cut_everywhere(const std::filesystem::path& file, bool whitespace_only) {
    const std::string bytes = test::read_text(file);
    ASSERT_GT(bytes.size(), 100u);
    const MeshData whole = read_mesh(file);
    const auto cut = dir / ("cut" + file.extension().string());
    std::map<std::string, int> kinds;
    std::vector<std::size_t> accepted;
    const auto start = std::chrono::steady_clock::now();
    const auto tried = offsets(bytes.size());
    for (const std::size_t k : tried) {
      test::write_text(cut, bytes.substr(0, k));
      try {
        const MeshData part = read_mesh(cut);
        accepted.push_back(k);
        SCOPED_TRACE("prefix of " + std::to_string(k) + " of " + std::to_string(bytes.size()) + " bytes was accepted");
        test::expect_same_mesh(whole, part);
        if (whitespace_only) {
          EXPECT_TRUE(only_whitespace(std::string_view(bytes).substr(k))) << "it dropped more than whitespace";
        }
        if (::testing::Test::HasFailure()) return;
      } catch (const MeshFileError& e) {
        ++kinds[reason_kind(e.reason())];
        if (e.file() != cut || !std::string(e.what()).starts_with(cut.string() + ": ") || e.reason().empty() ||
            e.reason().find("no reason given") != std::string::npos) {
          ADD_FAILURE() << "prefix of " << k << " bytes: the error must name the file and a reason: " << e.what();
          return;
        }
      } catch (const std::exception& e) {
        ADD_FAILURE() << "prefix of " << k << " bytes: not a MeshFileError: " << e.what();
        return;
      }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << file.filename().string() << ": " << bytes.size() << " bytes, " << tried.size() << " prefixes in "
              << seconds << " s; " << accepted.size() << " accepted (same mesh)";
    if (!accepted.empty()) std::cout << ", the shortest " << accepted.front() << " bytes";
    std::cout << "\n";
    for (const auto& [kind, n] : kinds) std::cout << "  " << n << " x " << kind << "\n";
    RecordProperty(file.filename().string() + "_prefixes", static_cast<int>(tried.size()));
  }

  /// gmsh's own binary file of `m`, msh version 2.2 or 4.1 (our writers write ASCII only).
  std::filesystem::path binary_file(const MeshData& m, double version, const std::string& name) {
    write_mesh(m, dir / "ascii.msh");
    const GmshSession inner;
    GmshSession::clear_models();
    gmsh::open((dir / "ascii.msh").string());
    gmsh::option::setNumber("Mesh.MshFileVersion", version);
    gmsh::option::setNumber("Mesh.Binary", 1);
    gmsh::option::setNumber("Mesh.SaveAll", 1);
    gmsh::write((dir / name).string());
    gmsh::option::setNumber("Mesh.Binary", 0);
    GmshSession::clear_models();
    return dir / name;
  }

  static MeshData cube() {
    MeshData m = test::kuhn_cube();
    infer_boundary_classification(m);
    return m;
  }

  test::ScratchDir dir;
  const GmshSession session;  // one gmsh for the thousands of reads
};

TEST_F(IoTruncation, Msh22Ascii) {
  // Without facets: read_mesh infers the classification of every prefix it accepts.
  test::write_text(dir / "cube22.msh", test::msh22_text(test::kuhn_cube()));
  cut_everywhere(dir / "cube22.msh", true);
}

TEST_F(IoTruncation, Msh41Ascii3D) {
  write_mesh(cube(), dir / "cube41.msh");
  cut_everywhere(dir / "cube41.msh", true);
}

TEST_F(IoTruncation, Msh41Ascii2D) {
  write_mesh(test::classified_square(), dir / "square41.msh");
  cut_everywhere(dir / "square41.msh", true);
}

TEST_F(IoTruncation, Msh41Binary) { cut_everywhere(binary_file(cube(), 4.1, "binary41.msh"), true); }

TEST_F(IoTruncation, Msh22Binary) { cut_everywhere(binary_file(cube(), 2.2, "binary22.msh"), true); }

TEST_F(IoTruncation, Vtk) {
  write_mesh(cube(), dir / "cube.vtk");
  cut_everywhere(dir / "cube.vtk", false);
}

/// The cube in the 5.1 layout (vtk51_writer.hpp), with its regions as a FIELD array and
/// VTK 9's METADATA blocks.
std::string cube_51(const test::Vtk51Layout& layout) {
  const MeshData cube = test::kuhn_cube();
  test::Vtk51Content v = test::vtk51_of(cube);
  v.cell_data.push_back(test::region_array("CellEntityIds", cube));
  return test::vtk51_text(v, layout);
}

// A cut that leaves out CELL_DATA (or only a METADATA block's end) is a whole file of the
// same mesh: more than whitespace may go.
TEST_F(IoTruncation, Vtk51Ascii) {
  test::write_text(dir / "cube51.vtk", cube_51({false, "vtktypeint64", true}));
  cut_everywhere(dir / "cube51.vtk", false);
}

TEST_F(IoTruncation, Vtk51Binary) {
  for (const char* index_type : {"vtktypeint64", "vtktypeint32"}) {
    SCOPED_TRACE(index_type);
    test::write_text(dir / "cube51-binary.vtk", cube_51({true, index_type, true}));
    cut_everywhere(dir / "cube51-binary.vtk", false);
  }
}

TEST_F(IoTruncation, Medit) {
  write_mesh(cube(), dir / "cube.mesh");
  cut_everywhere(dir / "cube.mesh", true);
}

}  // namespace
}  // namespace meshswap::io
