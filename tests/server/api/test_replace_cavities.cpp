// Mesh.replaceCavities on the database (server/api/db_mesh_cavities.cpp): each cavity whole
// or not at all, a bad one refused with its reason, the mesh valid either way.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "../db/db_fixtures.hpp"
#include "api/db_mesh.hpp"
#include "api/db_model.hpp"
#include "db/error.hpp"

namespace meshswap::api {
namespace {

using idl::EntityTopology;
using idl::EntityType;
using Ids = std::vector<std::uint64_t>;
using Made = std::vector<std::uint32_t>;
using Offsets = std::vector<std::int32_t>;

struct Mesh {
  explicit Mesh(io::MeshData data) : instance(std::make_shared<MeshInstance>(db::from_mesh_data(std::move(data)))) {}
  std::shared_ptr<MeshInstance> instance;
  DbMesh mesh{instance};
  std::uint64_t root = mesh.getRootSet();

  Ids all(EntityType type) {
    Ids out;
    mesh.getEntities(root, type, EntityTopology::ALL_TOPOLOGIES, out);
    return out;
  }
  /// Every cell's vertices (each cell's in order; the cells sorted): what a refused call
  /// must leave as it was.
  std::vector<Ids> cells_snapshot() {
    Ids adjacent;
    std::vector<std::int32_t> offsets;
    mesh.getEntArrAdj(all(instance->db().dim() == 3 ? EntityType::REGION : EntityType::FACE), EntityType::VERTEX,
                      adjacent, offsets);
    std::vector<Ids> out;
    for (std::size_t i = 0; i + 1 < offsets.size(); ++i) out.emplace_back(adjacent.begin() + offsets[i], adjacent.begin() + offsets[i + 1]);
    std::sort(out.begin(), out.end());
    return out;
  }
};

/// The tet (a b c d) made positive by swapping its last two vertices when it is not, the
/// orientation computed here, independently of the database.
std::array<std::uint64_t, 4> positive(const Ids& v, std::span<const double> xyz, std::array<int, 4> t) {
  const auto p = [&](int i, int k) { return xyz[3 * static_cast<std::size_t>(t[static_cast<std::size_t>(i)]) + static_cast<std::size_t>(k)]; };
  double a[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) a[i][k] = p(i + 1, k) - p(0, k);
  }
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  if (det < 0) std::swap(t[2], t[3]);
  return {v[static_cast<std::size_t>(t[0])], v[static_cast<std::size_t>(t[1])], v[static_cast<std::size_t>(t[2])],
          v[static_cast<std::size_t>(t[3])]};
}

/// two_tets (0 1 2 3), (1 0 2 4): the edge 3-4 crosses their shared face, so they become
/// the three tets around it (a 2-3 swap).
struct TwoThree {
  Mesh m{db::testing::two_tets_data()};
  Ids vertices = m.all(EntityType::VERTEX);
  Ids old = m.all(EntityType::REGION);
  Ids made_vertices;

  TwoThree() {
    const auto xyz = db::testing::two_tets_data().xyz;
    for (auto [a, b] : {std::pair{0, 1}, {1, 2}, {2, 0}}) {
      const auto t = positive(vertices, xyz, {a, b, 3, 4});
      made_vertices.insert(made_vertices.end(), t.begin(), t.end());
    }
  }
  void replace(const Ids& old_cells, const std::vector<std::uint32_t>& made, const Ids& new_vertices, Ids& cells,
               Ids& facets) {
    m.mesh.replaceCavities(m.root, 0, old_cells, made, Offsets{0, static_cast<std::int32_t>(old_cells.size())},
                           new_vertices, Offsets{0, static_cast<std::int32_t>(new_vertices.size() / 4)}, Ids{0}, cells,
                           facets);
  }
};

template <typename Call>
std::string refusal(Call call, int expected_code) {
  try {
    call();
  } catch (const db::DbError& e) {
    EXPECT_EQ(static_cast<int>(e.code()), expected_code) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "the call was accepted";
  return "";
}

TEST(ReplaceCavities, TwoTetsBecomeThreeAroundTheEdge) {
  TwoThree s;
  Ids cells, facets;
  s.replace(s.old, {0, 0}, s.made_vertices, cells, facets);
  ASSERT_EQ(cells.size(), 3u);
  Ids live = s.m.all(EntityType::REGION);
  std::sort(live.begin(), live.end());
  Ids sorted_cells = cells;
  std::sort(sorted_cells.begin(), sorted_cells.end());
  EXPECT_EQ(live, sorted_cells);
  EXPECT_EQ(s.m.all(EntityType::FACE).size(), 9u);  // six outer faces kept, three new inside
  Ids adjacent;
  std::vector<std::int32_t> offsets;
  s.m.mesh.getEntArrAdj(cells, EntityType::FACE, adjacent, offsets);
  EXPECT_EQ(facets, adjacent);
  for (std::uint64_t c : s.old) EXPECT_FALSE(s.m.instance->db().is_live(db::Handle{c}));
  db::testing::expect_valid(s.m.instance->db());
}

TEST(ReplaceCavities, ALaterCavityMayReplaceCellsAnEarlierOneMade) {
  TwoThree s;
  // cavity 0: 2 -> 3; cavity 1: those 3 (oldMade 1, 2, 3) -> the two tets of the start.
  Ids back;
  for (int i : {0, 1, 2, 3, 1, 0, 2, 4}) back.push_back(s.vertices[static_cast<std::size_t>(i)]);
  Ids old = s.old;
  old.insert(old.end(), {0, 0, 0});
  Ids new_vertices = s.made_vertices;
  new_vertices.insert(new_vertices.end(), back.begin(), back.end());
  Ids cells, facets;
  s.m.mesh.replaceCavities(s.m.root, 0, old, Made{0, 0, 1, 2, 3}, Offsets{0, 2, 5}, new_vertices, Offsets{0, 3, 5}, Ids{0, 0},
                           cells, facets);
  ASSERT_EQ(cells.size(), 5u);
  EXPECT_EQ(s.m.all(EntityType::REGION).size(), 2u);
  for (std::uint64_t c : {cells[3], cells[4]}) EXPECT_TRUE(s.m.instance->db().is_live(db::Handle{c}));
  EXPECT_EQ(s.m.all(EntityType::FACE).size(), 7u);
  std::vector<Ids> expected{Ids(back.begin(), back.begin() + 4), Ids(back.begin() + 4, back.end())};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(s.m.cells_snapshot(), expected);
  db::testing::expect_valid(s.m.instance->db());
}

TEST(ReplaceCavities, BadCavitiesAreRefusedAndChangeNothing) {
  struct Case {
    const char* name;
    int code;
    const char* reason;
    void (*spoil)(TwoThree&, Ids& old, std::vector<std::uint32_t>& made, Ids& new_vertices);
  };
  const Case cases[] = {
      {"an inverted new cell", 12, "inverted",
       [](TwoThree&, Ids&, std::vector<std::uint32_t>&, Ids& nv) { std::swap(nv[0], nv[1]); }},
      {"a new cell missing (a hole)", 12, "",
       [](TwoThree&, Ids&, std::vector<std::uint32_t>&, Ids& nv) { nv.resize(8); }},
      {"a new cell twice (overlap)", 12, "",
       [](TwoThree&, Ids&, std::vector<std::uint32_t>&, Ids& nv) {
         const Ids first(nv.begin(), nv.begin() + 4);  // a copy: a vector may not insert from itself
         nv.insert(nv.end(), first.begin(), first.end());
       }},
      // Each of its facets named twice from the same side: the first one named says so.
      {"one new cell twice, and no other", 12, "two new cells overlap across a facet",
       [](TwoThree&, Ids&, std::vector<std::uint32_t>&, Ids& nv) {
         const Ids first(nv.begin(), nv.begin() + 4);
         nv = first;
         nv.insert(nv.end(), first.begin(), first.end());
       }},
      {"one old cell only", 12, "",
       [](TwoThree&, Ids& old, std::vector<std::uint32_t>& made, Ids&) { old.resize(1); made.resize(1); }},
      {"an old cell that is a vertex", 7, "not a live cell",
       [](TwoThree& s, Ids& old, std::vector<std::uint32_t>&, Ids&) { old[0] = s.vertices[0]; }},
      {"an old cell named twice", 12, "named twice",
       [](TwoThree&, Ids& old, std::vector<std::uint32_t>&, Ids&) { old[1] = old[0]; }},
      {"oldMade naming a cell not made", 19, "has not made",
       [](TwoThree&, Ids&, std::vector<std::uint32_t>& made, Ids&) { made[0] = 1; }},
      {"a new vertex that is a cell", 7, "not a live vertex",
       [](TwoThree& s, Ids&, std::vector<std::uint32_t>&, Ids& nv) { nv[0] = s.old[0]; }},
      {"a new cell that exists outside the cavity", 12, "",
       [](TwoThree& s, Ids& old, std::vector<std::uint32_t>& made, Ids& nv) {
         old.resize(1);
         made.resize(1);
         nv.clear();
         for (int i : {1, 0, 2, 4}) nv.push_back(s.vertices[static_cast<std::size_t>(i)]);
       }},
      {"a new cell on a repeated vertex", 12, "repeats a vertex",
       [](TwoThree&, Ids&, std::vector<std::uint32_t>&, Ids& nv) { nv[1] = nv[0]; }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    TwoThree s;
    const auto before = s.m.cells_snapshot();
    Ids old = s.old, new_vertices = s.made_vertices, cells, facets;
    std::vector<std::uint32_t> made{0, 0};
    c.spoil(s, old, made, new_vertices);
    const std::string message = refusal([&] { s.replace(old, made, new_vertices, cells, facets); }, c.code);
    EXPECT_NE(message.find("replaceCavities"), std::string::npos) << message;
    EXPECT_NE(message.find(c.reason), std::string::npos) << message;
    EXPECT_EQ(s.m.cells_snapshot(), before);
    EXPECT_EQ(s.m.all(EntityType::FACE).size(), 7u);
    db::testing::expect_valid(s.m.instance->db());
  }
}

// The new cells' inner facets need no lookup while every facet is on a cell (cavity_check's
// facets_elsewhere); a facet on no cell may be anywhere, and one on the new edge's vertices
// would be made twice.
TEST(ReplaceCavities, ANewFacetAlreadyThereOnNoCellIsRefused) {
  TwoThree s;
  // a facet on vertices 0, 3, 4 (on the model face): one the first and third new cells share
  auto& db = s.m.instance->db();
  const std::vector<db::Handle> lone{db::Handle{s.vertices[0]}, db::Handle{s.vertices[3]}, db::Handle{s.vertices[4]}};
  db.create_facet(lone, 0);
  ASSERT_EQ(db.facets_on_no_cell(), 1u);
  const auto before = s.m.cells_snapshot();
  Ids cells, facets;
  const std::string message = refusal([&] { s.replace(s.old, Made{0, 0}, s.made_vertices, cells, facets); }, 12);
  EXPECT_NE(message.find("two new cells would meet on a facet of another cell"), std::string::npos) << message;
  EXPECT_EQ(s.m.cells_snapshot(), before);
  EXPECT_EQ(s.m.all(EntityType::FACE).size(), 8u);
  db::testing::expect_valid(db);
}

TEST(ReplaceCavities, OffsetsThatDoNotFitAreRefused) {
  TwoThree s;
  Ids cells, facets;
  const auto call = [&](std::vector<std::int32_t> old_offsets, std::vector<std::int32_t> new_offsets) {
    s.m.mesh.replaceCavities(s.m.root, 0, s.old, Made{0, 0}, old_offsets, s.made_vertices, new_offsets, Ids{0}, cells,
                             facets);
  };
  EXPECT_NE(refusal([&] { call({0, 3}, {0, 3}); }, 5).find("oldOffsets"), std::string::npos);
  EXPECT_NE(refusal([&] { call({0, 2}, {0, 2}); }, 5).find("newOffsets"), std::string::npos);
  EXPECT_NE(refusal([&] { call({0, 1, 2}, {0, 3}); }, 5).find("oldOffsets"), std::string::npos);
  EXPECT_NE(refusal([&] { call({0, 2}, {0, 3, 3}); }, 5).find("newOffsets"), std::string::npos);
  EXPECT_EQ(s.m.all(EntityType::REGION), s.old);
}

TEST(ReplaceCavities, AFailingCavityLeavesTheOnesBeforeItApplied) {
  TwoThree s;
  // cavity 1 names the old cells cavity 0 already replaced.
  Ids old = s.old;
  old.insert(old.end(), s.old.begin(), s.old.end());
  Ids new_vertices = s.made_vertices;
  new_vertices.insert(new_vertices.end(), s.made_vertices.begin(), s.made_vertices.end());
  Ids cells, facets;
  const std::string message = refusal(
      [&] {
        s.m.mesh.replaceCavities(s.m.root, 0, old, Made{0, 0, 0, 0}, Offsets{0, 2, 4}, new_vertices, Offsets{0, 3, 6}, Ids{0, 0},
                                 cells, facets);
      },
      7);
  EXPECT_NE(message.find("cavity 1"), std::string::npos) << message;
  EXPECT_EQ(s.m.all(EntityType::REGION).size(), 3u);
  db::testing::expect_valid(s.m.instance->db());
}

TEST(ReplaceCavities, NewCellsAndFacetsJoinTheScopeSetAndTag) {
  TwoThree s;
  const std::uint64_t set = s.m.mesh.createEntSet(false);
  const std::uint64_t tag = s.m.mesh.createTag("swap", 1, idl::TagValueType::INTEGER);
  Ids cells, facets;
  s.m.mesh.replaceCavities(set, tag, s.old, Made{0, 0}, Offsets{0, 2}, s.made_vertices, Offsets{0, 3}, Ids{0}, cells, facets);
  for (std::uint64_t c : cells) EXPECT_TRUE(s.m.mesh.isEntContained(set, c));
  int inner = 0;
  for (std::uint64_t f : s.m.all(EntityType::FACE)) {
    if (!s.m.mesh.isEntContained(set, f)) continue;
    ++inner;
    EXPECT_EQ(s.m.mesh.getIntData(f, tag), 1);
  }
  EXPECT_EQ(inner, 3);  // the new faces; the six outer faces were there before
}

TEST(ReplaceCavities, TheDiagonalOfASquareFlips) {
  Mesh m{db::testing::square_data()};
  const Ids v = m.all(EntityType::VERTEX);
  const Ids old = m.all(EntityType::FACE);
  Ids cells, facets;
  m.mesh.replaceCavities(m.root, 0, old, Made{0, 0}, Offsets{0, 2}, Ids{v[0], v[1], v[3], v[1], v[2], v[3]}, Offsets{0, 2}, Ids{0},
                         cells, facets);
  std::vector<Ids> expected{{v[0], v[1], v[3]}, {v[1], v[2], v[3]}};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(m.cells_snapshot(), expected);
  EXPECT_EQ(facets.size(), 6u);
  db::testing::expect_valid(m.instance->db());
}


// ---- cavity streams: replaceCavities in batches, answered at collectCavities ---------------

/// The two tets of the start, (0 1 2 3) and (1 0 2 4): what the 2-3's three tets go back to.
Ids start_tets(const TwoThree& s) {
  Ids out;
  for (int i : {0, 1, 2, 3, 1, 0, 2, 4}) out.push_back(s.vertices[static_cast<std::size_t>(i)]);
  return out;
}

TEST(CavityStreams, ABatchNamesTheCellsOfTheBatchesBeforeIt) {
  TwoThree s;
  const std::uint64_t stream = s.m.mesh.openCavityStream(s.m.root, 0);
  s.m.mesh.streamCavities(stream, s.old, Made{0, 0}, Offsets{0, 2}, s.made_vertices, Offsets{0, 3}, Ids{0});
  EXPECT_EQ(s.m.all(EntityType::REGION).size(), 3u);  // applied at once, though unanswered
  // the 2-3's three tets, by their place among the stream's cells (oldMade 1, 2, 3)
  s.m.mesh.streamCavities(stream, Ids{0, 0, 0}, Made{1, 2, 3}, Offsets{0, 3}, start_tets(s), Offsets{0, 2}, Ids{0});
  Ids cells, facets;
  s.m.mesh.collectCavities(stream, cells, facets);
  ASSERT_EQ(cells.size(), 5u);
  EXPECT_EQ(facets.size(), 20u);
  Ids live = s.m.all(EntityType::REGION);
  std::sort(live.begin(), live.end());
  Ids last_two{cells[3], cells[4]};
  std::sort(last_two.begin(), last_two.end());
  EXPECT_EQ(live, last_two);
  db::testing::expect_valid(s.m.instance->db());
}

TEST(CavityStreams, CollectingAnswersTheCellsMadeSinceAndStartsTheCountAgain) {
  TwoThree s;
  const std::uint64_t stream = s.m.mesh.openCavityStream(s.m.root, 0);
  s.m.mesh.streamCavities(stream, s.old, Made{0, 0}, Offsets{0, 2}, s.made_vertices, Offsets{0, 3}, Ids{0});
  Ids three, facets;
  s.m.mesh.collectCavities(stream, three, facets);
  ASSERT_EQ(three.size(), 3u);
  // oldMade 1 would now stand for a cell made after the collect: there is none yet. The batch
  // is unanswered, so the stream's next call says so.
  s.m.mesh.streamCavities(stream, Ids{0, three[1], three[2]}, Made{1, 0, 0}, Offsets{0, 3}, start_tets(s),
                          Offsets{0, 2}, Ids{0});
  const std::string message = refusal([&] { s.m.mesh.collectCavities(stream, three, facets); }, 19);
  EXPECT_NE(message.find("has not made"), std::string::npos) << message;
  EXPECT_EQ(s.m.all(EntityType::REGION).size(), 3u);
  db::testing::expect_valid(s.m.instance->db());
}

// Both ways a mesh applies its batches: on its own thread (in process), or at once on the
// caller's (a server's).
TEST(CavityStreams, AFailedBatchEndsTheStreamAndEveryLaterCallSaysWhy) {
  for (const bool on_callers_thread : {false, true}) {
    SCOPED_TRACE(on_callers_thread ? "on the caller's thread" : "on the instance's thread");
    TwoThree s;
    if (on_callers_thread) s.m.instance->batches_on_callers_thread();
    const std::uint64_t stream = s.m.mesh.openCavityStream(s.m.root, 0);
    // On the instance's thread, a job ahead of the batches holds them all in the queue.
    std::atomic<bool> release{false};
    if (!on_callers_thread) {
      s.m.instance->in_background([&] {
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (!release.load() && std::chrono::steady_clock::now() < give_up) std::this_thread::yield();
      });
    }
    s.m.mesh.streamCavities(stream, s.old, Made{0, 0}, Offsets{0, 2}, s.made_vertices, Offsets{0, 3}, Ids{0});
    // batch 1 names the cells batch 0 replaced; it is unanswered, so it returns
    s.m.mesh.streamCavities(stream, s.old, Made{0, 0}, Offsets{0, 2}, s.made_vertices, Offsets{0, 3}, Ids{0});
    // A good batch after it is never applied: refused where the failure is known by then
    // (on the caller's thread), queued behind it and dropped where it is not.
    const auto good_batch = [&] {
      s.m.mesh.streamCavities(stream, Ids{0, 0, 0}, Made{1, 2, 3}, Offsets{0, 3}, start_tets(s), Offsets{0, 2}, Ids{0});
    };
    if (on_callers_thread) {
      EXPECT_NE(refusal(good_batch, 7).find("batch 1"), std::string::npos);
    } else {
      good_batch();
      release = true;
    }
    // collecting waits for every batch sent: it names the batch and cavity that failed, and
    // so does every later call on the stream, with the same error
    Ids cells, facets;
    const std::string message = refusal([&] { s.m.mesh.collectCavities(stream, cells, facets); }, 7);
    EXPECT_NE(message.find("batch 1"), std::string::npos) << message;
    EXPECT_NE(message.find("cavity 0: an old cell is not a live cell"), std::string::npos) << message;
    const std::string failure = message.substr(message.find("cavity stream"));
    EXPECT_EQ(refusal(good_batch, 7), "streamCavities: " + failure);
    EXPECT_EQ(refusal([&] { s.m.mesh.collectCavities(stream, cells, facets); }, 7), "collectCavities: " + failure);
    EXPECT_EQ(s.m.all(EntityType::REGION).size(), 3u);  // batch 0 stays applied, and only it
    db::testing::expect_valid(s.m.instance->db());
    s.m.mesh.closeCavityStream(stream);
  }
}

TEST(CavityStreams, ABatchSentJustBeforeItsMeshIsLetGoOfIsAppliedWhole) {
  TwoThree s;
  {
    DbMesh second(s.m.instance);  // another client of the same mesh, gone after one batch
    const std::uint64_t stream = second.openCavityStream(s.m.root, 0);
    second.streamCavities(stream, s.old, Made{0, 0}, Offsets{0, 2}, s.made_vertices, Offsets{0, 3}, Ids{0});
  }
  EXPECT_EQ(s.m.all(EntityType::REGION).size(), 3u);
  for (std::uint64_t c : s.old) EXPECT_FALSE(s.m.instance->db().is_live(db::Handle{c}));
  db::testing::expect_valid(s.m.instance->db());
}

TEST(CavityStreams, BadHandlesAreRefused) {
  TwoThree s;
  Ids cells, facets;
  EXPECT_NE(refusal([&] { s.m.mesh.openCavityStream(s.old[0], 0); }, 17).find("openCavityStream"), std::string::npos);
  EXPECT_NE(refusal([&] { s.m.mesh.collectCavities(77, cells, facets); }, 19).find("no such cavity stream"),
            std::string::npos);
  const std::uint64_t stream = s.m.mesh.openCavityStream(s.m.root, 0);
  s.m.mesh.closeCavityStream(stream);
  EXPECT_NE(refusal([&] { s.m.mesh.closeCavityStream(stream); }, 19).find("closeCavityStream: no such cavity stream"),
            std::string::npos);
  EXPECT_EQ(s.m.all(EntityType::REGION), s.old);
}

}  // namespace
}  // namespace meshswap::api
