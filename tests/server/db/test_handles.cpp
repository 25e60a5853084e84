#include <gtest/gtest.h>

#include "db/error.hpp"
#include "db_fixtures.hpp"

namespace meshswap::db {
namespace {
using testing::expect_valid;

TEST(Handle, EncodesKindGenerationAndIndex) {
  const Handle h = Handle::make(EntityType::face, 7, 123456);
  EXPECT_EQ(h.kind(), EntityType::face);
  EXPECT_EQ(h.generation(), 7u);
  EXPECT_EQ(h.index(), 123456u);
  EXPECT_FALSE(h.is_null());
  EXPECT_TRUE(Handle{}.is_null());
}

TEST(Handle, StaleHandleIsAnErrorNotTheNewOccupant) {
  MeshDb db(3);
  db.model().add({{3, 1}, "", {}});
  const Handle a = db.create_vertex({0, 0, 0}, 0);
  db.delete_entity(a);
  const Handle b = db.create_vertex({5, 5, 5}, 0);  // reuses a's slot
  EXPECT_EQ(a.index(), b.index());
  EXPECT_NE(a, b);
  EXPECT_FALSE(db.is_live(a));
  EXPECT_TRUE(db.is_live(b));
  try {
    db.coords(a);
    FAIL() << "a stale handle was accepted";
  } catch (const DbError& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_entity_handle);
    EXPECT_NE(std::string(e.what()).find("getVtxCoord"), std::string::npos);
  }
  EXPECT_EQ(db.coords(b)[0], 5.0);
}

TEST(Handle, ForeignAndForgedHandlesAreRejected) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  const Handle cell = db.cell_slots().handle(0);
  EXPECT_THROW(db.coords(cell), DbError);                                   // a cell is not a vertex
  EXPECT_FALSE(db.is_live(Handle::make(EntityType::vertex, 1, 999)));       // no such slot
  EXPECT_FALSE(db.is_live(Handle::make(EntityType::vertex, 2, 0)));         // wrong generation
  EXPECT_FALSE(db.is_live(Handle::make(EntityType::edge, 1, 0)));           // edges are not stored in 3D
  EXPECT_THROW(db.delete_entity(Handle{}), DbError);
  expect_valid(db);
}

TEST(SlotAllocator, GenerationWrapsPastZero) {
  SlotAllocator slots(EntityType::vertex);
  const std::uint32_t s = slots.allocate();
  for (std::uint32_t i = 0; i < Handle::kGenerationMask; ++i) {
    slots.release(s);
    ASSERT_EQ(slots.allocate(), s);
  }
  EXPECT_EQ(slots.handle(s).generation(), 1u);  // wrapped, and never 0
}

}  // namespace
}  // namespace meshswap::db
