// The .msh 4.1 model taken from the structure check (msh41_collector.hpp) against gmsh's own
// reading of the same file: the same MeshData from both, on files gmsh and we write; and the
// files it leaves to gmsh.
#include <gmsh.h>
#include <gtest/gtest.h>

#include "io/file_access.hpp"
#include "io/file_structure.hpp"
#include "io/gmsh_model.hpp"
#include "io/gmsh_session.hpp"
#include "io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {
using namespace detail;

std::optional<GmshModel> collected(const std::filesystem::path& file) {
  const GmshSession session;
  const FileBytes bytes = read_file_bytes(file);
  return read_msh_structure(bytes, file, gmsh_nodes_per_type);
}

/// Both readings of `file`, which the collector must take.
void expect_collected_as_gmsh_reads(const std::filesystem::path& file) {
  SCOPED_TRACE(file.filename().string());
  auto ours = collected(file);
  ASSERT_TRUE(ours.has_value()) << "left to gmsh";
  const MeshData by_gmsh = to_mesh_data(load_with_gmsh(file), FileFormat::Msh, file);
  test::expect_same_mesh(by_gmsh, to_mesh_data(*ours, FileFormat::Msh, file));
}

void save(const std::filesystem::path& file, bool binary, bool save_all, bool parametric) {
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::option::setNumber("Mesh.Binary", binary ? 1 : 0);
  gmsh::option::setNumber("Mesh.SaveAll", save_all ? 1 : 0);
  gmsh::option::setNumber("Mesh.SaveParametric", parametric ? 1 : 0);
  gmsh::write(file.string());
}

/// Two boxes glued into two volumes sharing a face (fragment), meshed; physical groups on
/// one volume, on some faces and on a curve, named and not.
void make_two_boxes(const std::filesystem::path& dir) {
  const GmshSession session;
  GmshSession::clear_models();
  gmsh::model::occ::addBox(0, 0, 0, 1, 1, 1, 1);
  gmsh::model::occ::addBox(1, 0, 0, 1, 1, 1, 2);
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  gmsh::model::occ::fragment({{3, 1}}, {{3, 2}}, out, map);
  gmsh::model::occ::synchronize();
  gmsh::model::addPhysicalGroup(3, {1}, 5);
  gmsh::model::setPhysicalName(3, 5, "left");
  gmsh::model::addPhysicalGroup(2, {1, 2}, 9);
  gmsh::model::addPhysicalGroup(1, {3}, 11);
  gmsh::model::setPhysicalName(1, 11, "an edge");
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.5);
  gmsh::model::mesh::generate(3);
  save(dir / "boxes-ascii.msh", false, true, false);
  save(dir / "boxes-binary.msh", true, true, false);
  save(dir / "boxes-grouped-only.msh", false, false, false);
  save(dir / "boxes-parametric.msh", false, true, true);
  save(dir / "boxes-parametric-binary.msh", true, true, true);
  GmshSession::clear_models();
}

TEST(Msh41Collector, GivesWhatGmshReadsOfGmshsFiles) {
  test::ScratchDir dir;
  make_two_boxes(dir.path());
  for (const char* name : {"boxes-ascii.msh", "boxes-binary.msh", "boxes-grouped-only.msh", "boxes-parametric.msh",
                           "boxes-parametric-binary.msh"})
    expect_collected_as_gmsh_reads(dir / name);
}

TEST(Msh41Collector, GivesWhatGmshReadsOfOurFiles) {
  test::ScratchDir dir;
  MeshData cube = test::kuhn_box(2, 2, 2);
  infer_boundary_classification(cube);
  cube.physicals.push_back({2, 20, "sides", {1, 3}});
  cube.physicals.push_back({3, 30, "", {1}});
  write_mesh(cube, dir / "cube.msh");
  write_mesh(test::classified_square(), dir / "square.msh");
  write_mesh(cube, dir / "cube-binary.msh", OutputFormat::msh41_binary);
  write_mesh(test::classified_square(), dir / "square-binary.msh", OutputFormat::msh41_binary);
  for (const char* name : {"cube.msh", "square.msh", "cube-binary.msh", "square-binary.msh"})
    expect_collected_as_gmsh_reads(dir / name);
}

/// Our cube's file with `edit` applied to its text.
std::filesystem::path edited_cube(const test::ScratchDir& dir, const std::string& name,
                                  const std::function<void(std::string&)>& edit) {
  MeshData cube = test::kuhn_box(1, 1, 1);
  infer_boundary_classification(cube);
  write_mesh(cube, dir / "plain.msh");
  std::string text = test::read_text(dir / "plain.msh");
  edit(text);
  test::write_text(dir / name, text);
  return dir / name;
}

TEST(Msh41Collector, LeavesTheUnusualToGmsh) {
  test::ScratchDir dir;
  const auto other_section = edited_cube(dir, "other.msh", [](std::string& t) {
    t += "$Comments\nmade by hand\n$EndComments\n";
  });
  const auto no_entities = edited_cube(dir, "no-entities.msh", [](std::string& t) {
    const auto from = t.find("$Entities"), to = t.find("$EndEntities\n") + 13;
    t.erase(from, to - from);
  });
  const auto unlisted_entity = edited_cube(dir, "unlisted.msh", [](std::string& t) {
    const auto block = t.find("\n3 1 4 ", t.find("$Elements"));
    ASSERT_NE(block, std::string::npos);
    t.replace(block, 6, "\n3 9 4 ");
  });
  const auto least_int_bound = edited_cube(dir, "least-int.msh", [](std::string& t) {
    // The volume, last of $Entities: its last bounding surface becomes INT_MIN.
    const auto end = t.find("\n$EndEntities");
    const auto last = t.rfind(' ', end);
    t.replace(last + 1, end - last - 1, "-2147483648");
  });
  for (const auto& file : {other_section, no_entities, unlisted_entity, least_int_bound}) {
    SCOPED_TRACE(file.filename().string());
    EXPECT_FALSE(collected(file).has_value());
  }
  // Unusual, not wrong: gmsh still reads the first one, as before.
  EXPECT_EQ(read_mesh(other_section).cell_count(), 6u);
}

}  // namespace
}  // namespace meshswap::io
