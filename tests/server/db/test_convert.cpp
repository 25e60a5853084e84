#include <gtest/gtest.h>

#include "db/error.hpp"
#include "db_fixtures.hpp"

namespace meshswap::db {
namespace {

void expect_same(const io::MeshData& a, const io::MeshData& b) {
  EXPECT_EQ(a.dim, b.dim);
  EXPECT_EQ(a.xyz, b.xyz);
  EXPECT_EQ(a.vertex_class, b.vertex_class);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.cell_class, b.cell_class);
  EXPECT_EQ(a.facets, b.facets);
  EXPECT_EQ(a.facet_class, b.facet_class);
}

TEST(Convert, RoundTripThroughTheDatabaseKeepsEverything) {
  for (const io::MeshData& data : {testing::two_tets_data(), testing::square_data()}) {
    const MeshDb db = from_mesh_data(data);
    testing::expect_valid(db);
    expect_same(to_mesh_data(db), data);
  }
}

TEST(Convert, AnRvalueGivesItsCoordinatesToTheDatabaseNotACopy) {
  // What the Python module relies on: the points' one copy becomes the database's.
  for (const io::MeshData& data : {testing::two_tets_data(), testing::square_data()}) {
    io::MeshData given = data;
    const double* points = given.xyz.data();
    MeshDb db = from_mesh_data(std::move(given));
    testing::expect_valid(db);
    EXPECT_EQ(db.vertex_xyz(0), points) << "the same memory";
    expect_same(to_mesh_data(db), data);
    const std::uint32_t added = db.create_vertex({9, 9, 9}, db.vertex_class(0)).index();  // it grows past them
    EXPECT_EQ(added, data.vertex_count());
    EXPECT_EQ(db.vertex_xyz(added)[2], 9.0);
    EXPECT_EQ(db.vertex_xyz(0)[0], data.xyz[0]);
  }
}

TEST(Convert, DumpAfterDeletionRenumbersDensely) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  db.delete_entity(db.cell_slots().handle(1));
  for (std::uint32_t f = 0; f < db.facet_slots().size(); ++f) {
    if (db.facet_slots().live(f) && db.facet_cells(f)[0] == MeshDb::kNone) db.delete_facet_slot(f);
  }
  db.delete_entity(db.vertex_slots().handle(4));
  db.set_classification(db.facet_slots().handle(db.cell_facets(0)[3]), 0);  // now on the boundary
  testing::expect_valid(db);
  const io::MeshData out = to_mesh_data(db);
  EXPECT_EQ(out.vertex_count(), 4u);
  EXPECT_EQ(out.cells, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(out.facet_count(), 4u);
}

TEST(Convert, ListedFacetThatIsNoCellFacetIsRefused) {
  io::MeshData data = testing::two_tets_data();
  data.facets[0] = 4;  // (4 2 3) is no facet of either tet
  EXPECT_THROW(from_mesh_data(data), DbError);
}

TEST(Convert, ClassificationOnAnUnknownModelEntityIsRefused) {
  io::MeshData data = testing::two_tets_data();
  data.cell_class[1] = {3, 9};
  EXPECT_THROW(from_mesh_data(data), DbError);
}

}  // namespace
}  // namespace meshswap::db
