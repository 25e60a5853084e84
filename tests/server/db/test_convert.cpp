#include <gtest/gtest.h>

#include "db/error.hpp"
#include "db_fixtures.hpp"
#include "gen/jittered_grid.hpp"
#include "gen/random_cube.hpp"
#include "io/mesh_io.hpp"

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

/// Slot by slot: the same vertices, cells, facets, their orientations, sides and classes,
/// and each vertex's cells in the same order.
void expect_same_slots(const MeshDb& a, const MeshDb& b) {
  ASSERT_EQ(a.vertex_slots().size(), b.vertex_slots().size());
  ASSERT_EQ(a.facet_slots().size(), b.facet_slots().size());
  ASSERT_EQ(a.cell_slots().size(), b.cell_slots().size());
  for (std::uint32_t v = 0; v < a.vertex_slots().size(); ++v) {
    EXPECT_EQ(a.vertex_cells(v), b.vertex_cells(v)) << "vertex " << v;
    EXPECT_EQ(a.vertex_class(v), b.vertex_class(v)) << "vertex " << v;
  }
  for (std::uint32_t f = 0; f < a.facet_slots().size(); ++f) {
    EXPECT_EQ(a.facet_vertices(f), b.facet_vertices(f)) << "facet " << f;
    EXPECT_EQ(a.facet_cells(f), b.facet_cells(f)) << "facet " << f;
    EXPECT_EQ(a.facet_class(f), b.facet_class(f)) << "facet " << f;
  }
  for (std::uint32_t c = 0; c < a.cell_slots().size(); ++c) {
    EXPECT_EQ(a.cell_vertices(c), b.cell_vertices(c)) << "cell " << c;
    EXPECT_EQ(a.cell_facets(c), b.cell_facets(c)) << "cell " << c;
    EXPECT_EQ(a.cell_class(c), b.cell_class(c)) << "cell " << c;
  }
}

std::vector<io::MeshData> meshes_of_every_kind() {
  io::MeshData two_regions = gen::random_cube(300, 4);  // the cells beside x = 1/2 on a region of their own
  for (std::size_t c = 0; c < two_regions.cell_count(); ++c) {
    if (two_regions.xyz[3 * two_regions.cells[4 * c]] < 0.5) two_regions.cell_class[c].tag = 2;
  }
  two_regions.facets.clear();
  two_regions.facet_class.clear();
  two_regions.model.push_back({{3, 2}, "", {}});
  return {testing::two_tets_data(), testing::square_data(), gen::random_cube(300, 3), gen::jittered_grid_cube(400, 1),
          two_regions};
}

/// The database as one cell at a time makes it: every vertex, the listed facets, then the
/// cells, each finding its facets in the facet index (create_cell_slot).
MeshDb cell_by_cell(const io::MeshData& data) {
  MeshDb db(data.dim);
  db.model() = model_of(data);
  for (std::size_t v = 0; v < data.vertex_count(); ++v) db.create_vertex_slot(&data.xyz[3 * v], db.model().at(data.vertex_class[v], "test"));
  const auto m = static_cast<std::size_t>(data.dim), n = m + 1;
  for (std::size_t f = 0; f < data.facet_count(); ++f) db.create_facet_slot(&data.facets[m * f], db.model().at(data.facet_class[f], "test"));
  for (std::size_t c = 0; c < data.cell_count(); ++c) {
    const ModelIndex region = db.model().at(data.cell_class[c], "test");
    db.create_cell_slot(&data.cells[n * c], region, region);
  }
  db.lower_elements() = data.lower;
  return db;
}

TEST(Convert, TheReadsFacetSortGivesTheSameDatabaseSlotBySlot) {
  for (const io::MeshData& given : meshes_of_every_kind()) {
    io::CellFacetSort sort;
    const io::MeshData data = io::checked_mesh(given, "mesh", nullptr, {.sort = &sort});
    ASSERT_EQ(sort.by_key.size(), data.cell_count() * static_cast<std::size_t>(data.dim + 1));
    const MeshDb looked_up = cell_by_cell(data);
    const MeshDb by_runs = from_mesh_data(data, std::move(sort));
    testing::expect_valid(by_runs);
    expect_same_slots(looked_up, by_runs);
    expect_same(to_mesh_data(by_runs), to_mesh_data(looked_up));
  }
}

TEST(Convert, TheReadsFacetSortTakesTheCoordinatesOverToo) {
  io::CellFacetSort sort;
  io::MeshData data = io::checked_mesh(gen::random_cube(200, 2), "mesh", nullptr, {.sort = &sort});
  const io::MeshData kept = data;
  const double* points = data.xyz.data();
  const MeshDb db = from_mesh_data(std::move(data), std::move(sort));
  EXPECT_EQ(db.vertex_xyz(0), points);
  expect_same(to_mesh_data(db), kept);
}

TEST(Convert, AFacetSortOfAnotherMeshIsRefused) {
  io::CellFacetSort sort;
  const io::MeshData data = io::checked_mesh(testing::two_tets_data(), "mesh", nullptr, {.sort = &sort});
  sort.by_key.pop_back();
  EXPECT_THROW(from_mesh_data(data, std::move(sort)), DbError);
}

TEST(Convert, AListedFacetOnNoCellIsRefusedByTheSortedBuildToo) {
  io::CellFacetSort sort;
  io::MeshData data = io::checked_mesh(testing::two_tets_data(), "mesh", nullptr, {.sort = &sort});
  data.facets[0] = 4;  // (4 2 3) is no facet of either tet
  try {
    from_mesh_data(data, std::move(sort));
    FAIL() << "expected DbError";
  } catch (const DbError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a facet of any cell"), std::string::npos) << e.what();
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
