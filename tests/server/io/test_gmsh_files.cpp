// Files written by gmsh itself (msh 2.2 ASCII, msh 4.1 binary), made here through gmsh's API,
// then read: the result must match what gmsh had in memory.
#include <gmsh.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>

#include "io/element_types.hpp"
#include "io/gmsh_model.hpp"
#include "io/gmsh_session.hpp"
#include "io/mesh_io.hpp"
#include "support/sanitizers.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {

/// What gmsh meshed, copied before the files are read (read_mesh clears gmsh's models).
struct GmshTruth {
  std::vector<std::size_t> node_tags;  ///< increasing
  std::vector<double> xyz;             ///< in node tag order
  std::vector<std::size_t> cell_nodes; ///< in element tag order
  std::size_t facets = 0;
};

GmshTruth record(int dim) {
  GmshTruth t;
  std::vector<double> coords, param;
  gmsh::model::mesh::getNodes(t.node_tags, coords, param, -1, -1, false, false);
  std::vector<std::size_t> order(t.node_tags.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return t.node_tags[a] < t.node_tags[b]; });
  std::vector<std::size_t> sorted;
  for (auto i : order) sorted.push_back(t.node_tags[i]), t.xyz.insert(t.xyz.end(), &coords[3 * i], &coords[3 * i] + 3);
  t.node_tags = sorted;
  std::vector<std::size_t> tags, nodes;
  gmsh::model::mesh::getElementsByType(dim == 3 ? 4 : 2, tags, nodes);
  std::vector<std::size_t> by_tag(tags.size());
  std::iota(by_tag.begin(), by_tag.end(), std::size_t{0});
  std::sort(by_tag.begin(), by_tag.end(), [&](auto a, auto b) { return tags[a] < tags[b]; });
  const std::size_t per = static_cast<std::size_t>(dim + 1);
  for (auto i : by_tag) t.cell_nodes.insert(t.cell_nodes.end(), &nodes[per * i], &nodes[per * i] + per);
  std::vector<std::size_t> facet_tags, facet_nodes;  // (gmsh appends to non-empty outputs)
  gmsh::model::mesh::getElementsByType(dim == 3 ? 2 : 1, facet_tags, facet_nodes);
  t.facets = facet_tags.size();
  return t;
}

void save(const std::filesystem::path& file, double version, bool binary) {
  gmsh::option::setNumber("Mesh.MshFileVersion", version);
  gmsh::option::setNumber("Mesh.Binary", binary ? 1 : 0);
  gmsh::write(file.string());
}

/// A 1 x 2 x 3 box, meshed; volume in physical group 7 "solid", its 6 sides in 8 "skin".
/// msh 2.2 keeps physical tags only for the elements it saves by group (Mesh.SaveAll = 0:
/// tets and triangles); msh 4.1 keeps them in $Entities, so it saves everything.
GmshTruth make_box(const test::ScratchDir& dir) {
  const GmshSession session;
  GmshSession::clear_models();
  gmsh::model::occ::addBox(0, 0, 0, 1, 2, 3, 1);
  gmsh::model::occ::synchronize();
  gmsh::model::addPhysicalGroup(3, {1}, 7);
  gmsh::model::setPhysicalName(3, 7, "solid");
  gmsh::model::addPhysicalGroup(2, {1, 2, 3, 4, 5, 6}, 8);
  gmsh::model::setPhysicalName(2, 8, "skin");
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.6);
  gmsh::model::mesh::generate(3);
  save(dir / "box22.msh", 2.2, false);
  gmsh::option::setNumber("Mesh.SaveAll", 1);
  save(dir / "box41b.msh", 4.1, true);
  save(dir / "box41.msh", 4.1, false);
  return record(3);
}

void expect_matches(const MeshData& m, const GmshTruth& t, bool exact_coordinates) {
  ASSERT_EQ(m.vertex_count(), t.node_tags.size());
  ASSERT_EQ(m.cells.size(), t.cell_nodes.size());
  EXPECT_EQ(m.facet_count(), t.facets);
  if (exact_coordinates) {
    EXPECT_EQ(0, std::memcmp(m.xyz.data(), t.xyz.data(), t.xyz.size() * sizeof(double)));
  }
  for (std::size_t i = 0; i < m.xyz.size(); ++i) ASSERT_NEAR(m.xyz[i], t.xyz[i], 1e-14);
  const std::size_t per = static_cast<std::size_t>(m.dim + 1);
  for (std::size_t c = 0; c < m.cell_count(); ++c) {
    std::vector<std::size_t> got, want(&t.cell_nodes[per * c], &t.cell_nodes[per * c] + per);
    for (std::size_t k = 0; k < per; ++k) got.push_back(t.node_tags[m.cells[per * c + k]]);
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    ASSERT_EQ(got, want) << "cell " << c;
    ASSERT_GT(test::signed_measure(m, c), 0) << "cell " << c;
  }
}

void expect_box_classification(const MeshData& m) {
  auto count = [&](int dim) { return std::count_if(m.model.begin(), m.model.end(), [&](auto& e) { return e.ref.dim == dim; }); };
  EXPECT_EQ(count(3), 1);
  EXPECT_EQ(count(2), 6);
  for (const auto& r : m.facet_class) EXPECT_TRUE(r.dim == 2 && r.tag >= 1 && r.tag <= 6);
  ASSERT_EQ(m.physicals.size(), 2u);
  EXPECT_EQ(m.physicals[0].name, "skin");
  EXPECT_EQ(m.physicals[0].entity_tags, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(m.physicals[1].name, "solid");
  EXPECT_EQ(m.physicals[1].tag, 7);
}

TEST(IoGmshFiles, Msh22Ascii) {
  test::ScratchDir dir;
  const GmshTruth truth = make_box(dir);
  ReadReport report;
  const MeshData m = read_mesh(dir / "box22.msh", &report);
  EXPECT_FALSE(report.classification_inferred);
  expect_matches(m, truth, false);
  expect_box_classification(m);
}

TEST(IoGmshFiles, Msh41BinaryIsBitExactAndHasTopology) {
  test::ScratchDir dir;
  const GmshTruth truth = make_box(dir);
  const MeshData m = read_mesh(dir / "box41b.msh");
  expect_matches(m, truth, true);
  expect_box_classification(m);
  EXPECT_EQ(std::count_if(m.model.begin(), m.model.end(), [](auto& e) { return e.ref.dim == 1; }), 12);
  EXPECT_EQ(std::count_if(m.model.begin(), m.model.end(), [](auto& e) { return e.ref.dim == 0; }), 8);
  const auto& volume = m.model.back();
  EXPECT_EQ(volume.ref, (ModelRef{3, 1}));
  auto sides = volume.boundary_tags;
  std::sort(sides.begin(), sides.end());
  EXPECT_EQ(sides, (std::vector<int>{1, 2, 3, 4, 5, 6}));
}

TEST(IoGmshFiles, AsciiAndBinary41GiveTheSameMeshUpToGmshsPrintedDigits) {
  test::ScratchDir dir;
  make_box(dir);
  MeshData ascii = read_mesh(dir / "box41.msh");
  const MeshData binary = read_mesh(dir / "box41b.msh");
  ASSERT_EQ(ascii.xyz.size(), binary.xyz.size());
  for (std::size_t i = 0; i < ascii.xyz.size(); ++i) ASSERT_NEAR(ascii.xyz[i], binary.xyz[i], 1e-14);
  ascii.xyz = binary.xyz;  // gmsh prints %.16g: not always enough digits
  test::expect_same_mesh(ascii, binary);
}

TEST(IoGmshFiles, OurRewriteOfAGmshFileReadsBackTheSame) {
  test::ScratchDir dir;
  make_box(dir);
  const MeshData m = read_mesh(dir / "box41b.msh");
  write_mesh(m, dir / "ours.msh");
  test::expect_same_mesh(test::as_msh41_keeps_it(m), read_mesh(dir / "ours.msh"));
}

TEST(IoGmshFiles, PlanarSurfaceMeshIs2D) {
  test::ScratchDir dir;
  GmshTruth truth;
  {
    const GmshSession session;
    GmshSession::clear_models();
    gmsh::model::occ::addRectangle(0, 0, 0, 2, 1, 1);
    gmsh::model::occ::synchronize();
    gmsh::option::setNumber("Mesh.MeshSizeMax", 0.3);
    gmsh::option::setNumber("Mesh.SaveAll", 1);
    gmsh::model::mesh::generate(2);
    save(dir / "rect.msh", 2.2, false);
    truth = record(2);
  }
  const MeshData m = read_mesh(dir / "rect.msh");
  EXPECT_EQ(m.dim, 2);
  expect_matches(m, truth, false);
  EXPECT_EQ(std::count_if(m.model.begin(), m.model.end(), [](auto& e) { return e.ref.dim == 1; }), 4);
}

// gmsh 4.8 builds a prism's basis with new[] and frees it with delete: AddressSanitizer stops
// the process there (alloc-dealloc-mismatch). The sanitized build leaves the prisms' counts
// (types 6, 13, 18) to the release build's run of this test.
bool is_prism(int type) { return type == 6 || type == 13 || type == 18; }

// The node counts read_mesh takes without gmsh (element_types.hpp) are gmsh's own.
TEST(IoGmshFiles, TheElementTypesReadWithoutGmshHaveGmshsNodeCounts) {
  const GmshSession session;
  for (int type = 1; type < static_cast<int>(detail::kMshNodesPerType.size()); ++type) {
    if (swap::kAddressSanitizer && is_prism(type)) continue;
    std::string name;
    int dim = 0, order = 0, nodes = 0, primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(type, name, dim, order, nodes, local, primary);
    EXPECT_EQ(detail::listed_nodes_per_type(type), nodes) << "type " << type << " (" << name << ")";
  }
  EXPECT_EQ(detail::listed_nodes_per_type(0), 0);
  EXPECT_EQ(detail::listed_nodes_per_type(92), 0) << "a type not listed is gmsh's to give";
  EXPECT_EQ(detail::gmsh_nodes_per_type(92), 64) << "gmsh's third-order hexahedron, through the plugin";
}

}  // namespace
}  // namespace meshswap::io
