#include <cstring>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "db/error.hpp"
#include "db_fixtures.hpp"

namespace meshswap::db {
namespace {
using testing::expect_valid;

std::vector<Handle> drain(const MeshDb& db, EntityIterator& it) {
  std::vector<Handle> out;
  Handle h;
  while (db.next(it, h)) out.push_back(h);
  return out;
}

TEST(Iterator, VisitsEachLiveEntityOnceThenReturnsFalse) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  auto it = db.begin_iteration(db.sets().root(), EntityType::vertex, std::nullopt);
  EXPECT_EQ(drain(db, it).size(), 5u);
  Handle h;
  EXPECT_FALSE(db.next(it, h));  // stays at the end
  auto faces = db.begin_iteration(db.sets().root(), EntityType::face, Topology::triangle);
  EXPECT_EQ(drain(db, faces).size(), 7u);
  auto wrong_topology = db.begin_iteration(db.sets().root(), EntityType::face, Topology::tetrahedron);
  EXPECT_TRUE(drain(db, wrong_topology).empty());
}

TEST(Iterator, SurvivesDeletionOfTheEntityItWouldReturnNext) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  auto it = db.begin_iteration(db.sets().root(), EntityType::region, std::nullopt);
  Handle first;
  ASSERT_TRUE(db.next(it, first));
  db.delete_entity(db.cell_slots().handle(1));  // the one it would return next
  Handle h;
  EXPECT_FALSE(db.next(it, h));
}

TEST(Iterator, OverASetSkipsDeletedMembers) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  const Handle set = db.create_set();
  db.add_to_set(set, db.cell_slots().handle(0));
  db.add_to_set(set, db.cell_slots().handle(1));
  db.add_to_set(set, db.vertex_slots().handle(3));
  auto it = db.begin_iteration(set, EntityType::region, std::nullopt);
  Handle h;
  ASSERT_TRUE(db.next(it, h));
  EXPECT_EQ(h, db.cell_slots().handle(0));
  db.delete_entity(db.cell_slots().handle(1));
  EXPECT_FALSE(db.next(it, h));
}

// MeshDb::drain, the block calls' way through an iteration, against next() one at a time.
TEST(Iterator, DrainGivesWhatNextWouldGiveInItsOrderAndEndsTheIteration) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  const Handle set = db.create_set();
  for (Handle h : {db.cell_slots().handle(1), db.vertex_slots().handle(3), db.cell_slots().handle(0)}) db.add_to_set(set, h);
  db.delete_entity(db.cell_slots().handle(1));  // a dead slot in the root's cells, a dead member of the set
  struct Case {
    Handle set;
    EntityType type;
    std::optional<Topology> topology;
    int advanced;  // next() calls before the drain
  };
  const Handle root = db.sets().root();
  for (const Case& c : {Case{root, EntityType::vertex, std::nullopt, 0}, Case{root, EntityType::vertex, std::nullopt, 2},
                        Case{root, EntityType::face, Topology::triangle, 1}, Case{root, EntityType::region, std::nullopt, 0},
                        Case{root, EntityType::face, Topology::tetrahedron, 0}, Case{root, EntityType::edge, std::nullopt, 0},
                        Case{set, EntityType::region, std::nullopt, 0}, Case{set, EntityType::vertex, std::nullopt, 0}}) {
    auto one_by_one = db.begin_iteration(c.set, c.type, c.topology);
    auto drained = db.begin_iteration(c.set, c.type, c.topology);
    Handle h;
    for (int i = 0; i < c.advanced; ++i) {
      ASSERT_TRUE(db.next(one_by_one, h));
      ASSERT_TRUE(db.next(drained, h));
    }
    std::vector<Handle> out{Handle{}};  // appended to, not replaced
    db.drain(drained, out);
    std::vector<Handle> expected{Handle{}};
    for (Handle x : drain(db, one_by_one)) expected.push_back(x);
    EXPECT_EQ(out, expected) << static_cast<int>(c.type) << " advanced " << c.advanced;
    EXPECT_FALSE(db.next(drained, h));
  }
  auto cells = db.begin_iteration(root, EntityType::region, std::nullopt);
  std::vector<Handle> live;
  db.drain(cells, live);
  EXPECT_EQ(live, (std::vector<Handle>{db.cell_slots().handle(0)}));
  // a member deleted after the iteration began is skipped, as next() skips it
  auto members = db.begin_iteration(set, EntityType::region, std::nullopt);
  db.delete_entity(db.cell_slots().handle(0));
  live.clear();
  db.drain(members, live);
  EXPECT_TRUE(live.empty());
}

TEST(EntitySets, AddRemoveContainsList) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  const Handle set = db.create_set();
  const Handle c0 = db.cell_slots().handle(0), c1 = db.cell_slots().handle(1), v2 = db.vertex_slots().handle(2);
  db.add_to_set(set, c1);
  db.add_to_set(set, v2);
  db.add_to_set(set, c1);  // no duplicates
  EXPECT_EQ(db.set_members(set), (std::vector<Handle>{c1, v2}));
  EXPECT_TRUE(db.set_contains(set, c1));
  EXPECT_FALSE(db.set_contains(set, c0));
  db.remove_from_set(set, c1);
  EXPECT_FALSE(db.set_contains(set, c1));
  EXPECT_EQ(db.set_members(set), (std::vector<Handle>{v2}));
  EXPECT_TRUE(db.set_contains(db.sets().root(), c0));
  EXPECT_EQ(db.set_members(db.sets().root()).size(), 5u + 7u + 2u);
}

TEST(EntitySets, DeletedEntityLeavesEverySet) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  const Handle set = db.create_set();
  const Handle c1 = db.cell_slots().handle(1);
  db.add_to_set(set, c1);
  db.delete_entity(c1);
  EXPECT_FALSE(db.set_contains(set, c1));
  EXPECT_TRUE(db.set_members(set).empty());
}

TEST(EntitySets, RootAndDestroyedSetsRefuseEdits) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  const Handle c0 = db.cell_slots().handle(0);
  EXPECT_THROW(db.add_to_set(db.sets().root(), c0), DbError);
  EXPECT_THROW(db.destroy_set(db.sets().root()), DbError);
  const Handle set = db.create_set();
  db.destroy_set(set);
  EXPECT_THROW(db.add_to_set(set, c0), DbError);
  EXPECT_THROW(db.set_members(set), DbError);
  const Handle reused = db.create_set();
  EXPECT_NE(reused, set);
  EXPECT_THROW(db.add_to_set(set, c0), DbError);  // the stale set handle stays stale
}

template <typename T>
std::span<const std::byte> bytes_of(const std::vector<T>& v) { return std::as_bytes(std::span(v)); }

TEST(Tags, EachTypeOnEntitiesAndSets) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  TagStore& tags = db.tags();
  const TagId i = tags.create("quality_flag", TagType::integer, 1);
  const TagId d = tags.create("size", TagType::real, 3);
  const TagId h = tags.create("partner", TagType::handle, 1);
  const TagId b = tags.create("note", TagType::bytes, 5);
  const Handle c0 = db.cell_slots().handle(0), set = db.create_set();
  const std::vector<std::int32_t> iv{42};
  const std::vector<double> dv{1.5, -2.0, 1e300};
  const std::vector<std::uint64_t> hv{db.cell_slots().handle(1).value};
  const std::vector<char> bv{'h', 'e', 'l', 'l', 'o'};
  tags.set(i, c0, TagType::integer, bytes_of(iv), "setIntData");
  tags.set(d, c0, TagType::real, bytes_of(dv), "setDblData");
  tags.set(h, set, TagType::handle, bytes_of(hv), "setEHData");
  tags.set(b, set, TagType::bytes, bytes_of(bv), "setData");
  auto got_i = tags.get(i, c0, TagType::integer, "getIntData");
  std::int32_t iv_back;
  std::memcpy(&iv_back, got_i.data(), 4);
  EXPECT_EQ(iv_back, 42);
  auto got_d = tags.get(d, c0, TagType::real, "getDblData");
  double dv_back[3];
  std::memcpy(dv_back, got_d.data(), 24);
  EXPECT_EQ(dv_back[2], 1e300);
  EXPECT_EQ(std::memcmp(tags.get(b, set, TagType::bytes, "getData").data(), "hello", 5), 0);
  EXPECT_EQ(tags.tags_on(c0), (std::vector<TagId>{i, d}));
}

TEST(Tags, MistakesAreNamedErrors) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  TagStore& tags = db.tags();
  const TagId i = tags.create("flag", TagType::integer, 1);
  EXPECT_THROW(tags.create("flag", TagType::real, 1), DbError);
  const Handle c0 = db.cell_slots().handle(0);
  const std::vector<std::int32_t> two{1, 2};
  try {
    tags.set(i, c0, TagType::integer, bytes_of(two), "setIntData");
    FAIL();
  } catch (const DbError& e) {
    EXPECT_EQ(e.code(), ErrorCode::bad_array_size);
  }
  try {
    tags.get(i, c0, TagType::integer, "getIntData");
    FAIL();
  } catch (const DbError& e) {
    EXPECT_EQ(e.code(), ErrorCode::tag_not_found);
  }
  EXPECT_THROW(tags.get(i, c0, TagType::real, "getDblData"), DbError);
  EXPECT_THROW(tags.info(99, "getTagName"), DbError);
}

TEST(Tags, InUseTagNeedsForceAndValuesGoWithTheirEntity) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  TagStore& tags = db.tags();
  const TagId i = tags.create("flag", TagType::integer, 1);
  const Handle c1 = db.cell_slots().handle(1);
  const std::vector<std::int32_t> one{1};
  tags.set(i, c1, TagType::integer, bytes_of(one), "setIntData");
  try {
    tags.destroy(i, false);
    FAIL();
  } catch (const DbError& e) {
    EXPECT_EQ(e.code(), ErrorCode::tag_in_use);
  }
  db.delete_entity(c1);
  EXPECT_FALSE(tags.has(i, c1));
  tags.destroy(i, false);  // no longer in use
  EXPECT_FALSE(tags.find("flag"));
}

}  // namespace
}  // namespace meshswap::db
