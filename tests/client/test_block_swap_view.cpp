// BlockSwapView over the database's Apis (the bypass linkage): the copy reuses the ids of
// the cells it removes, and a cell made since the last collect may be removed and its id
// given to another before the database has named either. Whatever the order, after finish()
// the database holds the copy's mesh, and the copy names each live cell by the database's
// handle of the cell on the same vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "../server/db/db_fixtures.hpp"
#include "api/db_mesh.hpp"
#include "api/db_model.hpp"
#include "views/block_swap_view.hpp"

namespace meshswap::views {
namespace {

using Tet = std::array<Local, 4>;

// two_tets_data: (0 1 2 3) and (1 0 2 4); the edge 3-4 crosses their shared face (0 1 2).
// Its 2-3 makes the three tets around 3-4, each positive with 4 before 3 (checked below by
// the database, which refuses an inverted cell).
const std::vector<Local> kTwoThree = {0, 1, 4, 3, 1, 2, 4, 3, 2, 0, 4, 3};
const std::vector<Local> kThreeTwo = {0, 1, 2, 3, 1, 0, 2, 4};

struct Bypass {
  std::shared_ptr<api::MeshInstance> instance =
      std::make_shared<api::MeshInstance>(db::from_mesh_data(db::testing::two_tets_data()));
  api::DbMesh mesh{instance};
  api::DbModel model{instance};
  api::DbRelations relations{instance};
  ApiMesh api{mesh, model, relations};
};

/// The database's cells, each as its sorted vertex handles.
std::set<std::vector<Id>> database_cells(api::DbMesh& mesh) {
  std::vector<Id> cells, vertices;
  mesh.getEntities(mesh.getRootSet(), idl::EntityType::REGION, idl::EntityTopology::ALL_TOPOLOGIES, cells);
  std::set<std::vector<Id>> out;
  for (Id c : cells) {
    mesh.getEntAdj(c, idl::EntityType::VERTEX, vertices);
    std::sort(vertices.begin(), vertices.end());
    out.insert(vertices);
  }
  return out;
}

/// A cell of the copy as its sorted vertex handles.
std::vector<Id> copy_cell(const BlockSwapView& view, Local c) {
  std::vector<Id> out;
  for (Local v : view.mesh().cell(c).vertices) out.push_back(view.mesh().vertex_handle(v));
  std::sort(out.begin(), out.end());
  return out;
}

/// The copy's live cells (those given), each as its sorted vertex handles; and the same
/// through the database's handle the copy holds for it.
void expect_named_as_the_database_names_them(const BlockSwapView& view, api::DbMesh& mesh,
                                            const std::vector<Local>& live) {
  std::set<std::vector<Id>> copy;
  for (Local c : live) {
    const std::vector<Id> by_copy = copy_cell(view, c);
    copy.insert(by_copy);
    std::vector<Id> by_database;
    mesh.getEntAdj(view.mesh().cell_handle(c), idl::EntityType::VERTEX, by_database);
    std::sort(by_database.begin(), by_database.end());
    EXPECT_EQ(by_database, by_copy) << "local cell " << c;
  }
  EXPECT_EQ(copy, database_cells(mesh));
}

TEST(BlockSwapView, NewCellsTakeTheIdsOfTheCellsTheyReplace) {
  Bypass b;
  BlockSwapView view(b.api, Scope{});
  const std::vector<Local> three = view.replace_cells(std::vector<Local>{0, 1}, kTwoThree, kNoLocal);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_EQ(std::set<Local>(three.begin(), three.end()), (std::set<Local>{0, 1, 2}));
  EXPECT_EQ(view.mesh().cell_count(), 3u);
  view.finish();
  expect_named_as_the_database_names_them(view, b.mesh, three);
  db::testing::expect_valid(b.instance->db());
}

TEST(BlockSwapView, ACellMadeAndReplacedBeforeTheDatabaseNamedItIsNamedRight) {
  Bypass b;
  BlockSwapView view(b.api, Scope{});
  std::vector<Local> live = view.replace_cells(std::vector<Local>{0, 1}, kTwoThree, kNoLocal);
  view.facets_in_scope();  // a pass ends: the cells made so far get their handles
  // Four swaps in one window, each removing the cells the one before made, each new cell
  // taking a removed one's id: by the last, the cells removed are the 6th to 8th made since
  // the collect, under ids 0 to 2.
  for (int round = 0; round < 2; ++round) {
    live = view.replace_cells(live, kThreeTwo, kNoLocal);
    ASSERT_EQ(live.size(), 2u);
    live = view.replace_cells(live, kTwoThree, kNoLocal);
    ASSERT_EQ(live.size(), 3u);
  }
  EXPECT_EQ(view.mesh().cell_count(), 3u);
  view.finish();
  expect_named_as_the_database_names_them(view, b.mesh, live);
  EXPECT_EQ(b.instance->db().count(b.instance->db().cell_type()), 3u);
  db::testing::expect_valid(b.instance->db());
}

TEST(BlockSwapView, WhatIsQueuedGoesToTheDatabaseWhenSentWithoutAFinish) {
  Bypass b;
  BlockSwapView view(b.api, Scope{});
  const std::set<std::vector<Id>> before = database_cells(b.mesh);
  const std::vector<Local> three = view.replace_cells(std::vector<Local>{0, 1}, kTwoThree, kNoLocal);
  EXPECT_EQ(database_cells(b.mesh), before);  // queued: far fewer than a batch
  view.send_queued();
  std::set<std::vector<Id>> copy;
  for (Local c : three) copy.insert(copy_cell(view, c));
  EXPECT_EQ(database_cells(b.mesh), copy);
  view.send_queued();  // nothing queued: nothing sent
  view.finish();
  expect_named_as_the_database_names_them(view, b.mesh, three);
  db::testing::expect_valid(b.instance->db());
}

TEST(BlockSwapView, ASetScopeHoldsExactlyTheSetsFacets) {
  Bypass b;
  std::vector<Id> facets;
  b.mesh.getEntities(b.mesh.getRootSet(), idl::EntityType::FACE, idl::EntityTopology::ALL_TOPOLOGIES, facets);
  ASSERT_GE(facets.size(), 3u);
  const Id set = b.mesh.createEntSet(false);
  const std::vector<Id> members{facets[0], facets[2]};
  b.mesh.addEntArrToSet(members, set);
  BlockSwapView view(b.api, Scope{set, std::nullopt});
  std::set<Id> scoped;
  for (Local f = 0; f < view.mesh().facet_count(); ++f) {
    if (view.in_scope(f)) scoped.insert(facets[f]);  // the copy numbers facets in the database's order
  }
  EXPECT_EQ(scoped, (std::set<Id>{facets[0], facets[2]}));
}

}  // namespace
}  // namespace meshswap::views
