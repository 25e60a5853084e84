// The IDL's Mesh, Model and Relations on the database (server/api), called directly.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "../db/db_fixtures.hpp"
#include "api/db_mesh.hpp"
#include "api/db_model.hpp"
#include "db/error.hpp"

namespace meshswap::api {
namespace {

using idl::EntityTopology;
using idl::EntityType;

struct TwoTets {
  std::shared_ptr<MeshInstance> instance =
      std::make_shared<MeshInstance>(db::from_mesh_data(db::testing::two_tets_data()));
  DbMesh mesh{instance};
  DbModel model{instance};
  DbRelations relations{instance};
  std::uint64_t root = mesh.getRootSet();

  std::vector<std::uint64_t> all(EntityType type) {
    std::vector<std::uint64_t> out;
    mesh.getEntities(root, type, EntityTopology::ALL_TOPOLOGIES, out);
    return out;
  }
};

/// The iBase code of the error `call` raises (-1 when it raises none).
template <typename Call>
int error_code_of(Call call) {
  try {
    call();
  } catch (const db::DbError& e) {
    return static_cast<int>(e.code());
  }
  return -1;
}

TEST(DbMesh, CountsAndEntitiesByTypeAndTopology) {
  TwoTets t;
  EXPECT_EQ(t.mesh.getGeometricDimension(), 3);
  EXPECT_EQ(t.mesh.getNumOfType(t.root, EntityType::VERTEX), 5);
  EXPECT_EQ(t.mesh.getNumOfType(t.root, EntityType::FACE), 7);
  EXPECT_EQ(t.mesh.getNumOfType(t.root, EntityType::REGION), 2);
  EXPECT_EQ(t.mesh.getNumOfType(t.root, EntityType::EDGE), 0);  // not stored in 3D
  EXPECT_EQ(t.mesh.getNumOfType(t.root, EntityType::ALL_TYPES), 14);
  EXPECT_EQ(t.mesh.getNumOfTopo(t.root, EntityTopology::TETRAHEDRON), 2);
  EXPECT_EQ(t.mesh.getNumOfTopo(t.root, EntityTopology::TRIANGLE), 7);
  EXPECT_EQ(t.all(EntityType::REGION).size(), 2u);
  for (std::uint64_t c : t.all(EntityType::REGION)) {
    EXPECT_EQ(t.mesh.getEntType(c), EntityType::REGION);
    EXPECT_EQ(t.mesh.getEntTopo(c), EntityTopology::TETRAHEDRON);
  }
}

TEST(DbMesh, AdjacencySingleAndBlockAgree) {
  TwoTets t;
  const auto cells = t.all(EntityType::REGION);
  std::vector<std::uint64_t> block;
  std::vector<std::int32_t> offsets;
  t.mesh.getEntArrAdj(cells, EntityType::VERTEX, block, offsets);
  ASSERT_EQ(offsets, (std::vector<std::int32_t>{0, 4, 8}));
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::vector<std::uint64_t> one;
    t.mesh.getEntAdj(cells[i], EntityType::VERTEX, one);
    EXPECT_TRUE(std::equal(one.begin(), one.end(), block.begin() + offsets[i]));
  }
  // The shared face has both cells; a boundary face one.
  std::size_t shared = 0;
  for (std::uint64_t f : t.all(EntityType::FACE)) {
    std::vector<std::uint64_t> sides;
    t.mesh.getEntAdj(f, EntityType::REGION, sides);
    shared += sides.size() == 2 ? 1 : 0;
  }
  EXPECT_EQ(shared, 1u);
}

TEST(DbMesh, CoordinatesBlockedAndInterleaved) {
  TwoTets t;
  const auto v = t.all(EntityType::VERTEX);
  std::vector<double> inter, blocked;
  t.mesh.getVtxArrCoords(v, idl::StorageOrder::INTERLEAVED, inter);
  t.mesh.getVtxArrCoords(v, idl::StorageOrder::BLOCKED, blocked);
  ASSERT_EQ(inter.size(), 15u);
  double x, y, z;
  t.mesh.getVtxCoord(v[3], x, y, z);
  EXPECT_EQ(inter[9], 0.2);
  EXPECT_EQ(inter[11], 1.0);
  EXPECT_EQ(x, 0.2);
  EXPECT_EQ(z, 1.0);
  EXPECT_EQ(blocked[3], inter[9]);       // x of vertex 3
  EXPECT_EQ(blocked[10 + 3], inter[11]);  // z of vertex 3
}

TEST(DbMesh, StaleForgedAndWrongTypeHandlesAreErrors) {
  TwoTets t;
  const std::uint64_t cell = t.all(EntityType::REGION)[0];
  std::vector<std::uint64_t> out;
  t.mesh.deleteEnt(cell);
  EXPECT_EQ(error_code_of([&] { t.mesh.getEntAdj(cell, EntityType::VERTEX, out); }), 7);  // invalid handle
  EXPECT_EQ(error_code_of([&] { t.mesh.getEntType(0x1234567); }), 7);
  double x, y, z;
  const std::uint64_t face = t.all(EntityType::FACE)[0];
  EXPECT_EQ(error_code_of([&] { t.mesh.getVtxCoord(face, x, y, z); }), 9);  // invalid type
  EXPECT_EQ(error_code_of([&] { t.mesh.getNumOfType(cell, EntityType::VERTEX); }), 17);  // not a set
  std::uint64_t next = 0;
  bool more = false;
  EXPECT_EQ(error_code_of([&] { t.mesh.getNextEntIter(99, next, more); }), 18);  // no such iterator
}

TEST(DbMesh, IteratorSurvivesDeletionOfItsNextEntity) {
  TwoTets t;
  const std::uint64_t it = t.mesh.initEntIter(t.root, EntityType::REGION, EntityTopology::ALL_TOPOLOGIES);
  const auto cells = t.all(EntityType::REGION);
  std::uint64_t e = 0;
  bool more = false;
  t.mesh.getNextEntIter(it, e, more);
  ASSERT_TRUE(more);
  EXPECT_EQ(e, cells[0]);
  t.mesh.deleteEnt(cells[1]);  // the next one
  t.mesh.getNextEntIter(it, e, more);
  EXPECT_FALSE(more);
  EXPECT_EQ(e, 0u);
  t.mesh.resetEntIter(it);
  t.mesh.getNextEntIter(it, e, more);
  EXPECT_TRUE(more);
  EXPECT_EQ(e, cells[0]);
  t.mesh.endEntIter(it);
  EXPECT_EQ(error_code_of([&] { t.mesh.resetEntIter(it); }), 18);
}

TEST(DbMesh, CreateEntFindsOrMakesAndRefusesInvertedCells) {
  TwoTets t;
  const auto v = t.all(EntityType::VERTEX);
  const auto cells = t.all(EntityType::REGION);
  std::vector<std::uint64_t> of_first;
  t.mesh.getEntAdj(cells[0], EntityType::VERTEX, of_first);
  std::uint64_t made = 0;
  idl::CreationStatus status;
  t.mesh.createEnt(EntityTopology::TETRAHEDRON, of_first, made, status);
  EXPECT_EQ(status, idl::CreationStatus::ALREADY_EXISTED);
  EXPECT_EQ(made, cells[0]);
  t.mesh.deleteEnt(cells[0]);
  std::swap(of_first[0], of_first[1]);  // inverted
  EXPECT_EQ(error_code_of([&] { t.mesh.createEnt(EntityTopology::TETRAHEDRON, of_first, made, status); }), 12);
  std::swap(of_first[0], of_first[1]);
  t.mesh.createEnt(EntityTopology::TETRAHEDRON, of_first, made, status);
  EXPECT_EQ(status, idl::CreationStatus::NEW);
  EXPECT_NE(made, cells[0]);  // a new handle, never the stale one
  t.relations.setEntClassification(made, t.relations.getEntClassification(cells[1]));
  EXPECT_TRUE(t.instance->db().is_valid()) << t.instance->db().problems().front();
}

TEST(DbMesh, CreateEntArrIsWholeOrNothing) {
  TwoTets t;
  const auto v = t.all(EntityType::VERTEX);
  const auto cells = t.all(EntityType::REGION);
  t.mesh.deleteEntArr(cells);
  std::vector<std::uint64_t> made;
  std::vector<idl::CreationStatus> statuses;
  // The first tet is fine, the second inverted: neither stays.
  const std::vector<std::uint64_t> both{v[0], v[1], v[2], v[3], v[0], v[1], v[2], v[4]};
  EXPECT_EQ(error_code_of([&] { t.mesh.createEntArr(EntityTopology::TETRAHEDRON, both, made, statuses); }), 12);
  EXPECT_EQ(t.mesh.getNumOfType(t.root, EntityType::REGION), 0);
}

TEST(DbMesh, SetsAndTags) {
  TwoTets t;
  const auto faces = t.all(EntityType::FACE);
  const std::uint64_t set = t.mesh.createEntSet(false);
  t.mesh.addEntArrToSet(std::span(faces).first(3), set);
  EXPECT_EQ(t.mesh.getNumOfType(set, EntityType::FACE), 3);
  EXPECT_TRUE(t.mesh.isEntContained(set, faces[1]));
  EXPECT_FALSE(t.mesh.isEntContained(set, faces[4]));
  const std::uint64_t tag = t.mesh.createTag("swap-me", 1, idl::TagValueType::INTEGER);
  EXPECT_EQ(t.mesh.getTagHandle("swap-me"), tag);
  t.mesh.setIntData(faces[0], tag, 7);
  t.mesh.setIntData(set, tag, -1);  // tags on sets too
  EXPECT_EQ(t.mesh.getIntData(faces[0], tag), 7);
  EXPECT_EQ(t.mesh.getIntData(set, tag), -1);
  EXPECT_EQ(error_code_of([&] { t.mesh.getIntData(faces[1], tag); }), 14);  // tag not found
  std::vector<std::uint64_t> tags;
  t.mesh.getAllTags(faces[0], tags);
  EXPECT_EQ(tags, std::vector<std::uint64_t>{tag});
  const std::uint64_t real = t.mesh.createTag("weight", 1, idl::TagValueType::DOUBLE);
  t.mesh.setDblData(faces[2], real, 0.25);
  EXPECT_EQ(t.mesh.getDblData(faces[2], real), 0.25);
  const std::uint64_t bytes = t.mesh.createTag("note", 3, idl::TagValueType::BYTES);
  const std::byte abc[] = {std::byte{'a'}, std::byte{'b'}, std::byte{'c'}};
  t.mesh.setData(faces[2], bytes, abc);
  std::vector<std::byte> back;
  t.mesh.getData(faces[2], bytes, back);
  EXPECT_EQ(back.size(), 3u);
  EXPECT_EQ(back[2], std::byte{'c'});
  t.mesh.rmvTag(faces[0], tag);
  EXPECT_EQ(error_code_of([&] { t.mesh.getIntData(faces[0], tag); }), 14);
  EXPECT_EQ(error_code_of([&] { t.mesh.destroyTag(tag, false); }), 16);  // still on the set
  t.mesh.destroyTag(tag, true);
}

TEST(DbModelAndRelations, ClassificationRoundTrip) {
  TwoTets t;
  std::vector<std::uint64_t> regions, faces;
  t.model.getEntities(3, regions);
  t.model.getEntities(2, faces);
  ASSERT_EQ(regions.size(), 1u);
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_EQ(t.model.getEntType(regions[0]), 3);
  EXPECT_EQ(t.model.getEntId(regions[0]), 1);
  std::vector<std::uint64_t> bounding;
  t.model.getEntAdj(regions[0], 2, bounding);
  EXPECT_EQ(bounding, faces);
  const auto cells = t.all(EntityType::REGION);
  EXPECT_EQ(t.relations.getEntClassification(cells[0]), regions[0]);
  std::vector<std::uint64_t> classes;
  t.relations.getEntArrClassification(t.all(EntityType::FACE), classes);
  EXPECT_EQ(std::count(classes.begin(), classes.end(), faces[0]), 6);
  EXPECT_EQ(std::count(classes.begin(), classes.end(), regions[0]), 1);  // the shared face
  EXPECT_EQ(error_code_of([&] { t.relations.setEntClassification(cells[0], 99); }), 7);
  t.relations.rmvEntClassification(cells[0]);
  EXPECT_EQ(t.relations.getEntClassification(cells[0]), 0u);
}

TEST(DbMesh, LoadSaveThroughTheInterface) {
  TwoTets t;
  const auto dir = std::filesystem::temp_directory_path() / "meshswap-test-db-mesh";
  std::filesystem::create_directories(dir);
  const auto file = (dir / "two.msh").string();
  t.mesh.save(t.root, file, "");
  auto fresh = std::make_shared<MeshInstance>(3);
  DbMesh loaded(fresh);
  loaded.load(loaded.getRootSet(), file, "");
  EXPECT_EQ(loaded.getNumOfType(loaded.getRootSet(), EntityType::REGION), 2);
  EXPECT_EQ(error_code_of([&] { loaded.load(loaded.getRootSet(), file, ""); }), 1);  // already loaded
  DbMesh other(std::make_shared<MeshInstance>(3));
  EXPECT_EQ(error_code_of([&] { other.load(other.getRootSet(), (dir / "none.msh").string(), ""); }), 2);
  EXPECT_EQ(error_code_of([&] { t.mesh.save(t.root, "/nonexistent-dir/x.msh", ""); }), 3);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace meshswap::api
