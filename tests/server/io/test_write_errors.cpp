// write_mesh failures: the error names the output path and the reason, and no output (nor
// temporary) file is left behind.
#include <gtest/gtest.h>

#include "io/mesh_io.hpp"
#include "io/text_file.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {

void expect_write_error(const MeshData& m, const std::filesystem::path& file, const std::vector<std::string>& words) {
  try {
    write_mesh(m, file);
    ADD_FAILURE() << "no error writing " << file;
  } catch (const MeshFileError& e) {
    EXPECT_EQ(e.file(), file);
    for (const auto& w : words) EXPECT_NE(e.reason().find(w), std::string::npos) << "'" << w << "' is not in: " << e.what();
  }
}

TEST(IoWriteErrors, MissingDirectory) {
  test::ScratchDir dir;
  const auto file = dir / "no such dir" / "out.msh";
  expect_write_error(test::classified_square(), file, {"cannot create a file in directory", "No such file or directory"});
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_TRUE(test::list_dir(dir.path()).empty());
}

TEST(IoWriteErrors, UnknownExtension) {
  test::ScratchDir dir;
  expect_write_error(test::classified_square(), dir / "out.stl", {"unknown mesh file extension '.stl'"});
  EXPECT_TRUE(test::list_dir(dir.path()).empty());
}

TEST(IoWriteErrors, InvalidMeshIsRefusedBeforeAnythingIsWritten) {
  test::ScratchDir dir;
  MeshData m = test::classified_square();
  m.cells[5] = 99;
  for (const char* name : {"out.msh", "out.vtk", "out.mesh"})
    expect_write_error(m, dir / name, {"refusing to write an invalid mesh", "cell 1 names vertex 99"});
  EXPECT_TRUE(test::list_dir(dir.path()).empty());
}

// The cells' checks run beside the writing (write_mesh): what they refuse is said the same
// way, and leaves neither the file nor its temporary, nor touches an older file there.
TEST(IoWriteErrors, AnInvertedCellIsRefusedInEveryFormatAndTheOldFileKept) {
  test::ScratchDir dir;
  MeshData m = test::classified_square();
  std::swap(m.cells[0], m.cells[1]);  // cell 0 turned over
  for (const char* name : {"out.msh", "out.vtk", "out.vtu", "out.mesh"}) {
    test::write_text(dir / name, "previous");
    expect_write_error(m, dir / name, {"refusing to write an invalid mesh", "cell 0", "inverted"});
    EXPECT_EQ(test::read_text(dir / name), "previous") << name;
  }
  EXPECT_EQ(test::list_dir(dir.path()).size(), 4u) << "no temporary file is left";
}

TEST(IoWriteErrors, AnUnlistedBoundaryFacetIsRefused) {
  test::ScratchDir dir;
  MeshData m = test::classified_square();
  m.facets.resize(m.facets.size() - 2);  // the last boundary edge no longer listed
  m.facet_class.pop_back();
  expect_write_error(m, dir / "out.msh", {"refusing to write an invalid mesh", "boundary facet", "is not listed"});
  EXPECT_TRUE(test::list_dir(dir.path()).empty());
}

TEST(IoWriteErrors, AnInvalidMeshIsSaidBeforeWhatItsWriterRefuses) {
  test::ScratchDir dir;
  MeshData m = test::classified_square();
  m.physicals[0].name = "say \"hi\"";  // the .msh writer refuses this name
  std::swap(m.cells[0], m.cells[1]);     // and the checks beside it the cell
  expect_write_error(m, dir / "out.msh", {"refusing to write an invalid mesh", "inverted"});
  EXPECT_TRUE(test::list_dir(dir.path()).empty());
}

TEST(IoWriteErrors, TargetIsADirectory) {
  test::ScratchDir dir;
  std::filesystem::create_directory(dir / "out.msh");
  expect_write_error(test::classified_square(), dir / "out.msh", {"cannot rename the finished file into place"});
  EXPECT_EQ(test::list_dir(dir.path()), std::vector<std::string>{"out.msh"}) << "the temporary file must be gone";
  EXPECT_TRUE(std::filesystem::is_directory(dir / "out.msh"));
}

TEST(IoWriteErrors, FailedWriteKeepsTheOldFile) {
  test::ScratchDir dir;
  test::write_text(dir / "out.msh", "previous");
  MeshData m = test::classified_square();
  m.xyz[2] = 1.0;  // a 2D mesh off the plane z = 0
  expect_write_error(m, dir / "out.msh", {"2D meshes must lie in the plane z = 0"});
  EXPECT_EQ(test::read_text(dir / "out.msh"), "previous");
  EXPECT_EQ(test::list_dir(dir.path()), std::vector<std::string>{"out.msh"});
}

TEST(IoWriteErrors, PhysicalNameThatMshCannotHold) {
  test::ScratchDir dir;
  MeshData m = test::classified_square();
  m.physicals[0].name = "say \"hi\"";
  expect_write_error(m, dir / "out.msh", {"physical group name", "double quote"});
  EXPECT_TRUE(test::list_dir(dir.path()).empty());
}

TEST(IoWriteTextFile, WritesAtomically) {
  test::ScratchDir dir;
  write_text_file(dir / "report.json", "{\"a\": 1}\n");
  EXPECT_EQ(test::read_text(dir / "report.json"), "{\"a\": 1}\n");
  EXPECT_THROW(write_text_file(dir / "missing" / "report.json", "x"), MeshFileError);
  EXPECT_EQ(test::list_dir(dir.path()), std::vector<std::string>{"report.json"});
}

}  // namespace
}  // namespace meshswap::io
