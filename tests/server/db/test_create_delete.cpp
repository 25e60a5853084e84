#include <gtest/gtest.h>

#include "db/error.hpp"
#include "db_fixtures.hpp"

namespace meshswap::db {
namespace {
using testing::expect_valid;


TEST(CreateDelete, LoadedTwoTetsAreValidWithSevenFaces) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  expect_valid(db);
  EXPECT_EQ(db.count(EntityType::vertex), 5u);
  EXPECT_EQ(db.count(EntityType::face), 7u);
  EXPECT_EQ(db.count(EntityType::region), 2u);
}

TEST(CreateDelete, ExistingFacetComesBackAsAlreadyExisted) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  const Handle v0 = db.vertex_slots().handle(0), v1 = db.vertex_slots().handle(1), v2 = db.vertex_slots().handle(2);
  const std::uint32_t shared = db.cell_facets(0)[3];  // facet opposite vertex 3: (0 1 2)
  for (auto order : {std::vector<Handle>{v0, v1, v2}, std::vector<Handle>{v2, v0, v1}, std::vector<Handle>{v1, v0, v2}}) {
    auto [f, status] = db.create_facet(order, 1);
    EXPECT_EQ(status, CreationStatus::already_existed);
    EXPECT_EQ(f, db.facet_slots().handle(shared));
  }
  EXPECT_EQ(db.count(EntityType::face), 7u);
  expect_valid(db);
}

TEST(CreateDelete, ExistingCellComesBackAsAlreadyExisted) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  std::vector<Handle> v;
  for (std::uint32_t i : {1u, 2u, 3u, 0u}) v.push_back(db.vertex_slots().handle(i));
  auto [c, status] = db.create_cell(v, 1);
  EXPECT_EQ(status, CreationStatus::already_existed);
  EXPECT_EQ(c, db.cell_slots().handle(0));
  EXPECT_EQ(db.count(EntityType::region), 2u);
}

TEST(CreateDelete, InvertedOrFlatCellIsRefused) {
  MeshDb db(3);
  db.model().add({{3, 1}, "", {}});
  std::vector<Handle> v;
  for (auto p : {std::array<double, 3>{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}}) v.push_back(db.create_vertex(p, 0));
  EXPECT_THROW(db.create_cell(std::vector<Handle>{v[1], v[0], v[2], v[3]}, 0), DbError);  // inverted
  EXPECT_THROW(db.create_cell(std::vector<Handle>{v[0], v[1], v[2], v[4]}, 0), DbError);  // flat
  EXPECT_THROW(db.create_cell(std::vector<Handle>{v[0], v[1], v[2]}, 0), DbError);        // too few
  EXPECT_THROW(db.create_cell(std::vector<Handle>{v[0], v[0], v[2], v[3]}, 0), DbError);  // repeated
  EXPECT_EQ(db.count(EntityType::region), 0u);
  EXPECT_EQ(db.count(EntityType::face), 0u);  // a refused cell leaves no facets behind
}

TEST(CreateDelete, ThirdCellOnAFacetIsRefused) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  const Handle extra = db.create_vertex({0.1, 0.1, 2}, 0);
  // (0 1 2 extra) would put a third tet on the shared face (0 1 2).
  std::vector<Handle> v{db.vertex_slots().handle(0), db.vertex_slots().handle(1), db.vertex_slots().handle(2), extra};
  EXPECT_THROW(db.create_cell(v, 1), DbError);
  expect_valid(db);
}

TEST(CreateDelete, PaperOrderDeleteCellsThenFacetsThenVertices) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  const Handle cell = db.cell_slots().handle(1);
  const auto facets = db.adjacent(cell, EntityType::face);
  EXPECT_THROW(db.delete_entity(facets[0]), DbError);  // still bounds the cell
  db.delete_entity(cell);
  // The shared face (0 1 2) is now on the boundary: it must move to the model face.
  db.set_classification(db.facet_slots().handle(db.cell_facets(0)[3]), 0);
  expect_valid(db);
  const Handle v4 = db.vertex_slots().handle(4);
  EXPECT_THROW(db.delete_entity(v4), DbError);  // still on orphaned facets
  for (Handle f : facets) {
    if (db.adjacent(f, EntityType::region).empty()) {
      db.delete_entity(f);
      expect_valid(db);
    }
  }
  EXPECT_EQ(db.count(EntityType::face), 4u);
  db.delete_entity(v4);
  expect_valid(db);
  EXPECT_EQ(db.count(EntityType::vertex), 4u);
}

TEST(CreateDelete, RebuildAfterDeletionReusesSlotsAndStaysValid) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  const Handle old_cell = db.cell_slots().handle(1);
  std::vector<Handle> v;
  for (std::uint32_t i : {1u, 0u, 2u, 4u}) v.push_back(db.vertex_slots().handle(i));
  db.delete_entity(old_cell);
  auto [c, status] = db.create_cell(v, 1);
  EXPECT_EQ(status, CreationStatus::created_new);
  EXPECT_EQ(c.index(), old_cell.index());
  EXPECT_FALSE(db.is_live(old_cell));
  expect_valid(db);
}

TEST(CreateDelete, LapsedFacetIndexIsRebuiltWhenLookedUp) {
  // Cell 1 goes while the index has lapsed, then comes back on the same vertices: its
  // facets are found again (no new facet), and the existing shared facet is found by createEnt.
  MeshDb db = from_mesh_data(testing::two_tets_data());
  db.let_facet_index_lapse();
  std::vector<Handle> v;
  for (std::uint32_t i : {1u, 0u, 2u, 4u}) v.push_back(db.vertex_slots().handle(i));
  db.delete_entity(db.cell_slots().handle(1));
  db.let_facet_index_lapse();
  auto [c, status] = db.create_cell(v, 1);
  EXPECT_EQ(status, CreationStatus::created_new);
  EXPECT_EQ(db.count(EntityType::face), 7u);
  db.let_facet_index_lapse();
  const std::vector<Handle> shared{db.vertex_slots().handle(2), db.vertex_slots().handle(0), db.vertex_slots().handle(1)};
  auto [f, facet_status] = db.create_facet(shared, 1);
  EXPECT_EQ(facet_status, CreationStatus::already_existed);
  EXPECT_EQ(f, db.facet_slots().handle(db.cell_facets(0)[3]));
  db.let_facet_index_lapse();
  expect_valid(db);
}

TEST(CreateDelete, FacetsOnNoCellAreCountedAndTheOthersFoundOnTheirCells) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  EXPECT_EQ(db.facets_on_no_cell(), 0u);
  db.let_facet_index_lapse();
  // Every facet is on a cell: found among the cells of its first vertex, the index left lapsed.
  const std::uint32_t shared[] = {2, 0, 1}, missing[] = {3, 4, 0};
  EXPECT_EQ(db.find_facet(shared), db.cell_facets(0)[3]);
  EXPECT_EQ(db.find_facet(missing), MeshDb::kNone);
  const auto cells_of = [&](std::initializer_list<std::uint32_t> slots) {
    std::vector<Handle> v;
    for (std::uint32_t i : slots) v.push_back(db.vertex_slots().handle(i));
    return v;
  };
  db.delete_entity(db.cell_slots().handle(1));  // its three facets not shared are left on no cell
  EXPECT_EQ(db.facets_on_no_cell(), 3u);
  db.let_facet_index_lapse();
  auto [lone, status] = db.create_facet(cells_of({3, 4, 0}), 0);
  EXPECT_EQ(status, CreationStatus::created_new);
  EXPECT_EQ(db.facets_on_no_cell(), 4u);
  db.let_facet_index_lapse();
  EXPECT_EQ(db.find_facet(missing), lone.index());  // through the index: a facet on no cell is on no cell's list
  db.create_cell(cells_of({1, 0, 2, 4}), 1);
  EXPECT_EQ(db.facets_on_no_cell(), 1u);
  db.delete_entity(lone);
  EXPECT_EQ(db.facets_on_no_cell(), 0u);
  expect_valid(db);
}

TEST(CreateDelete, AdjacencyIsSymmetric) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  for (Handle c : {db.cell_slots().handle(0), db.cell_slots().handle(1)}) {
    for (Handle f : db.adjacent(c, EntityType::face)) {
      const auto cells = db.adjacent(f, EntityType::region);
      EXPECT_NE(std::find(cells.begin(), cells.end(), c), cells.end());
    }
    for (Handle v : db.adjacent(c, EntityType::vertex)) {
      const auto cells = db.adjacent(v, EntityType::region);
      EXPECT_NE(std::find(cells.begin(), cells.end(), c), cells.end());
    }
  }
  const Handle v0 = db.vertex_slots().handle(0);
  EXPECT_EQ(db.adjacent(v0, EntityType::face).size(), 5u);  // (012) and 2 outer faces per tet
  EXPECT_THROW(db.adjacent(v0, EntityType::edge), DbError);
}

TEST(CreateDelete, TwoDimensionalSquare) {
  MeshDb db = from_mesh_data(testing::square_data());
  expect_valid(db);
  EXPECT_EQ(db.count(EntityType::edge), 5u);
  EXPECT_EQ(db.count(EntityType::face), 2u);
  const Handle diagonal = db.facet_slots().handle(db.cell_facets(0)[1]);  // opposite vertex 1: (2 0)
  EXPECT_EQ(db.adjacent(diagonal, EntityType::face).size(), 2u);
  EXPECT_EQ(db.topology(db.cell_slots().handle(0)), Topology::triangle);
}

TEST(Validate, ReportsMisclassifiedBoundaryFacet) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  const std::uint32_t outer = db.cell_facets(0)[0];
  db.set_classification(db.facet_slots().handle(outer), 1);  // the region, not a model face
  const auto problems = db.problems();
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems.front().find("boundary"), std::string::npos) << problems.front();
}

TEST(Validate, ReportsUnclassifiedCell) {
  MeshDb db = from_mesh_data(testing::two_tets_data());
  db.set_classification(db.cell_slots().handle(0), kUnclassified);
  EXPECT_FALSE(db.is_valid());
}

}  // namespace
}  // namespace meshswap::db
