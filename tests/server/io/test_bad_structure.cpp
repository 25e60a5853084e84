// Files that are missing, unreadable, of an unknown kind, truncated or miscounted: each must
// end in a MeshFileError naming the file and the fault, never in a shorter mesh. (gmsh 4.8
// itself accepts several of these silently: see server/io/file_structure.hpp.)
#include <gmsh.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <iterator>
#include <sstream>

#include "io/gmsh_session.hpp"
#include "io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {

using test::expect_read_error;

class IoBadStructure : public ::testing::Test {
 protected:
  IoBadStructure() : box(test::kuhn_box(2, 2, 2)) { infer_boundary_classification(box); }

  /// Our writer's text of the box in `ext`, changed by `edit`, saved as bad<ext>.
  template <class Edit>
  std::filesystem::path edited(const std::string& ext, Edit edit) {
    write_mesh(box, dir / ("good" + ext));
    auto lines = test::split_lines(test::read_text(dir / ("good" + ext)));
    edit(lines);
    test::write_text(dir / ("bad" + ext), test::join_lines(lines));
    return dir / ("bad" + ext);
  }

  std::filesystem::path msh22(const std::function<void(std::vector<std::string>&)>& edit) {
    auto lines = test::split_lines(test::msh22_text(box));
    edit(lines);
    test::write_text(dir / "bad22.msh", test::join_lines(lines));
    return dir / "bad22.msh";
  }

  /// gmsh's own binary file of the box, msh version 2.2 or 4.1.
  std::filesystem::path binary_file(double version) {
    write_mesh(box, dir / "ours.msh");
    const auto file = dir / (version < 3 ? "binary22.msh" : "binary41.msh");
    {
      const GmshSession session;
      GmshSession::clear_models();
      gmsh::open((dir / "ours.msh").string());
      gmsh::option::setNumber("Mesh.MshFileVersion", version);
      gmsh::option::setNumber("Mesh.Binary", 1);
      gmsh::option::setNumber("Mesh.SaveAll", 1);
      gmsh::write(file.string());
      GmshSession::clear_models();
    }
    EXPECT_NO_THROW(read_mesh(file)) << "the binary file must be good before it is damaged";
    return file;
  }

  /// binary_file(version) cut to its first `keep` bytes (keep < 0: all but the last -keep).
  std::filesystem::path binary_cut(double version, long keep) {
    const auto file = binary_file(version);
    const std::string bytes = test::read_text(file);
    const auto size = static_cast<long>(bytes.size());
    test::write_text(file, bytes.substr(0, static_cast<std::size_t>(keep < 0 ? size + keep : keep)));
    return file;
  }

  test::ScratchDir dir;
  MeshData box;
};

TEST_F(IoBadStructure, MissingFile) { expect_read_error(dir / "none.msh", {"does not exist"}); }

TEST_F(IoBadStructure, DirectoryIsNotAFile) {
  std::filesystem::create_directory(dir / "folder.msh");
  expect_read_error(dir / "folder.msh", {"not a regular file"});
}

TEST_F(IoBadStructure, UnreadableFile) {
  write_mesh(box, dir / "locked.msh");
  ::chmod((dir / "locked.msh").c_str(), 0);
  if (::access((dir / "locked.msh").c_str(), R_OK) == 0) GTEST_SKIP() << "running with permission to read anything (root)";
  expect_read_error(dir / "locked.msh", {"cannot be opened for reading", "Permission denied"});
}

TEST_F(IoBadStructure, UnknownExtension) {
  test::write_text(dir / "a.stl", "solid\n");
  expect_read_error(dir / "a.stl", {"unknown mesh file extension", "'.stl'"});
  test::write_text(dir / "noext", "x");
  expect_read_error(dir / "noext", {"unknown mesh file extension", "''"});
}

TEST_F(IoBadStructure, NotAMshFile) {
  test::write_text(dir / "text.msh", "hello\n");
  expect_read_error(dir / "text.msh", {"$MeshFormat"});
  test::write_text(dir / "v3.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n");
  expect_read_error(dir / "v3.msh", {"unsupported .msh version '3.0'"});
}

// ---- msh 4.1 ASCII (our writer's output, edited) ----

TEST_F(IoBadStructure, Msh41CutInHalf) {
  expect_read_error(edited(".msh", [](auto& l) { l.resize(l.size() / 2); }), {"truncated"});
}

TEST_F(IoBadStructure, Msh41WithoutClosingLine) {
  expect_read_error(edited(".msh", [](auto& l) { l.pop_back(); }), {"truncated", "$EndElements"});
}

TEST_F(IoBadStructure, Msh41NodeCountAboveItsBlocks) {
  // The header is "blocks nodes 1 nodes"; 27 vertices in the 2 x 2 x 2 box.
  const auto file = edited(".msh", [](auto& l) {
    const auto i = test::line_index(l, "$Nodes") + 1;
    const auto blocks = l[i].substr(0, l[i].find(' '));
    l[i] = blocks + " 77 1 27";
  });
  expect_read_error(file, {"$Nodes declares 77 nodes but its entity blocks hold 27"});
}

TEST_F(IoBadStructure, Msh41ElementBlockCountBelowItsBlocks) {
  const auto file = edited(".msh", [](auto& l) {
    auto& header = l[test::line_index(l, "$Elements") + 1];
    const auto blocks = std::stoi(header.substr(0, header.find(' ')));
    header = std::to_string(blocks - 1) + header.substr(header.find(' '));
  });
  expect_read_error(file, {"$Elements section holds more than it declares"});
}

TEST_F(IoBadStructure, Msh41ElementBlockCountAboveItsBlocks) {
  const auto file = edited(".msh", [](auto& l) {
    auto& header = l[test::line_index(l, "$Elements") + 1];
    const auto blocks = std::stoi(header.substr(0, header.find(' ')));
    header = std::to_string(blocks + 1) + header.substr(header.find(' '));
  });
  expect_read_error(file, {"truncated $Elements section"});
}

// ---- msh 2.2 ASCII ----

TEST_F(IoBadStructure, Msh22NodeCountAboveTheNodesGiven) {
  const auto file = msh22([](auto& l) { l[test::line_index(l, "$Nodes") + 1] = "32"; });
  expect_read_error(file, {"truncated $Nodes section", "declares 32 nodes but holds only 27"});
}

TEST_F(IoBadStructure, Msh22NodeCountBelowTheNodesGiven) {
  const auto file = msh22([](auto& l) { l[test::line_index(l, "$Nodes") + 1] = "20"; });
  expect_read_error(file, {"$Nodes section holds more than it declares (20 nodes)"});
}

TEST_F(IoBadStructure, Msh22ElementCountBelowTheElementsGiven) {
  // gmsh alone reads the first N elements and ignores the rest.
  const auto file = msh22([](auto& l) { l[test::line_index(l, "$Elements") + 1] = "10"; });
  expect_read_error(file, {"$Elements section holds more than it declares (10 elements)"});
}

TEST_F(IoBadStructure, Msh22ElementCountAboveTheElementsGiven) {
  const auto file = msh22([](auto& l) {
    auto& count = l[test::line_index(l, "$Elements") + 1];
    count = std::to_string(std::stoi(count) + 3);
  });
  expect_read_error(file, {"truncated $Elements section"});
}

TEST_F(IoBadStructure, Msh22PartitionedElementIsRefusedBeforeGmshReadsIt) {
  // "tag type ntags physical elementary npartitions partition... nodes...": gmsh 4.8 crashes
  // on some inconsistent partitions (a fuzzer's finding), so none are read.
  const auto file = msh22([](auto& l) {
    std::istringstream in(l[test::line_index(l, "$Elements") + 2]);
    std::vector<std::string> words{std::istream_iterator<std::string>(in), {}};
    words[2] = "4";
    words.insert(words.begin() + 5, {"1", "2"});
    std::string line;
    for (const auto& w : words) line += (line.empty() ? "" : " ") + w;
    l[test::line_index(l, "$Elements") + 2] = line;
  });
  expect_read_error(file, {"lies in 1 partition(s)", "does not read partitioned 2.x files"});
}

TEST_F(IoBadStructure, Msh22CutInsideElements) {
  const auto file = msh22([](auto& l) { l.resize(l.size() - 5); });
  expect_read_error(file, {"truncated: the file ends inside its $Elements section"});
}

TEST_F(IoBadStructure, Msh22WithoutClosingLine) {
  expect_read_error(msh22([](auto& l) { l.pop_back(); }), {"truncated", "$EndElements"});
}

// ---- binary, written by gmsh ----

TEST_F(IoBadStructure, BinaryMsh22Truncated) {
  expect_read_error(binary_cut(2.2, 2000), {"truncated"});
  expect_read_error(binary_cut(2.2, -13), {"truncated", "$EndElements"});
}

TEST_F(IoBadStructure, BinaryMsh41Truncated) {
  expect_read_error(binary_cut(4.1, 3000), {"truncated"});
  expect_read_error(binary_cut(4.1, -13), {"truncated", "$EndElements"});
}

TEST_F(IoBadStructure, BinaryMsh22ElementOnAMissingNode) {
  // The last 4 bytes before "\n$EndElements\n" are the last node of the last element; node
  // 28 of 1..27 would crash gmsh.
  const auto file = binary_file(2.2);
  std::string bytes = test::read_text(file);
  const auto at = bytes.rfind("\n$EndElements") - 4;
  const std::int32_t missing = 28;
  std::memcpy(&bytes[at], &missing, 4);
  test::write_text(file, bytes);
  expect_read_error(file, {"names node 28, which the file does not define"});
}

// ---- legacy VTK ----

std::size_t keyword_line(const std::vector<std::string>& lines, const std::string& keyword) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].starts_with(keyword + " ")) return i;
  ADD_FAILURE() << "no " << keyword;
  return 0;
}

TEST_F(IoBadStructure, VtkPointCountAboveThePointsGiven) {
  const auto file = edited(".vtk", [](auto& l) { l[keyword_line(l, "POINTS")] = "POINTS 30 double"; });
  expect_read_error(file, {"truncated POINTS section", "declares 30 points but holds only 27"});
}

TEST_F(IoBadStructure, VtkPointCountBelowThePointsGiven) {
  const auto file = edited(".vtk", [](auto& l) { l[keyword_line(l, "POINTS")] = "POINTS 20 double"; });
  expect_read_error(file, {"POINTS section holds more than the 20 points"});
}

TEST_F(IoBadStructure, VtkCellCountAboveTheCellsGiven) {
  // 48 tets, 5 integers each.
  const auto file = edited(".vtk", [](auto& l) { l[keyword_line(l, "CELLS")] = "CELLS 50 250"; });
  expect_read_error(file, {"truncated CELLS section", "declares 50 cells but holds only 48"});
}

TEST_F(IoBadStructure, VtkCellSizeWrong) {
  const auto file = edited(".vtk", [](auto& l) { l[keyword_line(l, "CELLS")] = "CELLS 48 241"; });
  expect_read_error(file, {"CELLS declares a size of 241 integers but its 48 cells hold 240"});
}

TEST_F(IoBadStructure, VtkWithoutCellTypes) {
  const auto file = edited(".vtk", [](auto& l) { l.resize(keyword_line(l, "CELL_TYPES")); });
  expect_read_error(file, {"truncated: no CELL_TYPES section"});
}

TEST_F(IoBadStructure, VtkTypesFewerThanCells) {
  const auto file = edited(".vtk", [](auto& l) { l[keyword_line(l, "CELL_TYPES")] = "CELL_TYPES 40"; });
  expect_read_error(file, {"CELL_TYPES lists 40 types for 48 cells"});
}

TEST_F(IoBadStructure, VtkPointIndexOutOfRange) {
  // gmsh 4.8 crashes on this one.
  const auto file = edited(".vtk", [](auto& l) { l[keyword_line(l, "CELLS") + 1] = "4 0 1 3 27"; });
  expect_read_error(file, {"cell 0 names point 27, but there are 27 points"});
}

TEST_F(IoBadStructure, VtkCellWithTooFewPoints) {
  const auto file = edited(".vtk", [](auto& l) {
    l[keyword_line(l, "CELLS")] = "CELLS 48 239";
    l[keyword_line(l, "CELLS") + 1] = "3 0 1 3";
  });
  expect_read_error(file, {"cell 0 has 3 points but its VTK type 10 needs 4"});
}

// ---- Medit ----

TEST_F(IoBadStructure, MeditWithoutEnd) {
  expect_read_error(edited(".mesh", [](auto& l) { l.pop_back(); }), {"truncated", "End keyword"});
}

TEST_F(IoBadStructure, MeditTetCountAboveTheTetsGiven) {
  const auto file = edited(".mesh", [](auto& l) { l[test::line_index(l, "Tetrahedra") + 1] = "50"; });
  expect_read_error(file, {"truncated Tetrahedra section", "declares 50 entries but holds only 48"});
}

TEST_F(IoBadStructure, MeditTetCountBelowTheTetsGiven) {
  const auto file = edited(".mesh", [](auto& l) { l[test::line_index(l, "Tetrahedra") + 1] = "40"; });
  expect_read_error(file, {"Tetrahedra section holds more than the 40 entries"});
}

TEST_F(IoBadStructure, MeditCutInHalf) {
  expect_read_error(edited(".mesh", [](auto& l) { l.resize(l.size() / 2); }), {"truncated"});
}

TEST_F(IoBadStructure, MeditDimension2) {
  const auto file = edited(".mesh", [](auto& l) { l[test::line_index(l, "Dimension 3")] = "Dimension 2"; });
  expect_read_error(file, {"Dimension 2", "not supported"});
}

TEST_F(IoBadStructure, MeditUnknownKeyword) {
  const auto file = edited(".mesh", [](auto& l) { l.insert(l.end() - 1, "Foo"); });
  expect_read_error(file, {"unknown Medit keyword 'Foo'"});
}

// ---- gmsh's own parse errors ----

TEST_F(IoBadStructure, Msh41ElementOnAMissingNode) {
  // Node -1 crashes gmsh 4.8's reader: checked before gmsh sees it.
  const auto file = edited(".msh", [](auto& l) {
    auto& element = l[test::line_index(l, "$EndElements") - 1];
    element = element.substr(0, element.rfind(' ')) + " -1";
  });
  expect_read_error(file, {"names node -1, which the file does not define"});
}

TEST_F(IoBadStructure, PhysicalNameWithAnImpossibleDimension) {
  // gmsh 4.8 crashes on this one.
  box.physicals.push_back({3, 5, "solid", {1}});
  const auto file = edited(".msh", [](auto& l) { l[test::line_index(l, "$PhysicalNames") + 2] = "4000000000 5 \"solid\""; });
  expect_read_error(file, {"entity dimension 4000000000 in $PhysicalNames"});
}

TEST_F(IoBadStructure, GmshsOwnErrorIsReportedAndGmshRecovers) {
  // The first block of triangles ("2 tag 2 n") moved to volume 1: structurally fine, but
  // gmsh refuses triangles in a volume.
  const auto file = edited(".msh", [](auto& l) {
    std::size_t i = test::line_index(l, "$Elements") + 2;
    for (;;) {
      std::istringstream header(l[i]);
      int dim = 0, tag = 0, type = 0;
      std::size_t n = 0;
      header >> dim >> tag >> type >> n;
      if (type == 2) break;
      i += n + 1;
    }
    l[i] = "3 1" + l[i].substr(l[i].find(' ', 2));
  });
  expect_read_error(file, {"gmsh could not read it", "unsupported element in region"});
  // gmsh's state must survive its failure: the next good file reads in full.
  EXPECT_EQ(read_mesh(dir / "good.msh").cell_count(), 48u);
}

}  // namespace
}  // namespace meshswap::io
