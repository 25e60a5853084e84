// The cavity check's shortcut for a plain 2D edge flip (db/cavity_check.hpp): it must accept
// only cavities the full check accepts, and it must catch every flip of an edge of a convex
// quadrilateral. The full check (check_in_full) is the oracle: every cavity below goes to both.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "db/cavity_check.hpp"
#include "db/convert.hpp"
#include "db/error.hpp"
#include "db_fixtures.hpp"
#include "gen/shapes.hpp"

namespace meshswap::db {
namespace {

using Cell = std::array<std::uint32_t, 4>;

bool full_check_accepts(const MeshDb& db, std::span<const std::uint32_t> old, const std::vector<Cell>& made) {
  CavityChecker checker;
  try {
    checker.check_in_full(db, old, made, 0, "test", 0);
    return true;
  } catch (const DbError&) {
    return false;
  }
}

Cell rotated(const Cell& c, int k) {
  const auto at = [&](int i) { return c[static_cast<std::size_t>((i + k) % 3)]; };
  return {at(0), at(1), at(2), MeshDb::kNone};
}
Cell reversed(const Cell& c) { return {c[0], c[2], c[1], MeshDb::kNone}; }

// The cavities tried on the edge between cells c0 and c1: the flip as the swap makes it (and
// in other rotations and orders), and near misses: one new cell turned over, both turned,
// the old cells kept, a vertex of the flip replaced by another of the mesh.
struct Tried {
  std::vector<std::vector<Cell>> flips, near_misses;
};

Tried cavities_on(const MeshDb& db, std::uint32_t c0, std::uint32_t c1) {
  // r p q is c0 with the shared edge p q opposite r; s is c1's vertex off it.
  const Cell& v0 = db.cell_vertices(c0);
  const Cell& v1 = db.cell_vertices(c1);
  int i = 0;
  while (std::find(v1.begin(), v1.begin() + 3, v0[static_cast<std::size_t>(i)]) != v1.begin() + 3) ++i;
  int j = 0;
  while (std::find(v0.begin(), v0.begin() + 3, v1[static_cast<std::size_t>(j)]) != v0.begin() + 3) ++j;
  const Cell r_first = rotated(v0, i);  // r p q
  const std::uint32_t r = r_first[0], p = r_first[1], q = r_first[2], s = v1[static_cast<std::size_t>(j)];
  const Cell a{r, p, s, MeshDb::kNone}, b{s, q, r, MeshDb::kNone};
  std::uint32_t other = 0;  // a vertex of neither cell
  while (other == r || other == p || other == q || other == s) ++other;
  Tried t;
  for (int k = 0; k < 3; ++k) {
    t.flips.push_back({rotated(a, k), rotated(b, 2 - k)});
    t.flips.push_back({rotated(b, k), rotated(a, k)});
  }
  t.near_misses = {{reversed(a), b}, {a, reversed(b)}, {reversed(a), reversed(b)}, {v0, v1},
                   {{r, p, other, MeshDb::kNone}, {other, q, r, MeshDb::kNone}}};
  return t;
}

TEST(PlainEdgeFlips, AreAcceptedExactlyWhenTheFullCheckAcceptsThem) {
  const MeshDb db = from_mesh_data(gen::hole_mesh(1));
  std::size_t flips_accepted = 0, flips_refused = 0, misses = 0;
  for (std::uint32_t f = 0; f < db.facet_slots().size(); ++f) {
    if (!db.facet_slots().live(f)) continue;
    const auto [c0, c1] = db.facet_cells(f);
    if (c1 == MeshDb::kNone) continue;
    for (const auto& old : {std::array{c0, c1}, std::array{c1, c0}}) {
      const Tried tried = cavities_on(db, old[0], old[1]);
      for (const auto& made : tried.flips) {
        const bool full = full_check_accepts(db, old, made);
        EXPECT_EQ(is_plain_edge_flip(db, old, made), full) << "facet " << f;
        ++(full ? flips_accepted : flips_refused);
      }
      for (const auto& made : tried.near_misses) {
        EXPECT_FALSE(is_plain_edge_flip(db, old, made)) << "facet " << f;
        ++misses;
      }
    }
  }
  EXPECT_GT(flips_accepted, 10000u);  // ~6,400 interior edges, 2 orders, 6 ways each
  EXPECT_GT(misses, 10000u);
}

// The unit square's diagonal 0-2 flips to 1-3. With vertex 0 pulled in to (0.7, 0.4) the
// square is a dart, reflex at 0: the diagonal 1-3 passes outside it, the new cell (0 1 3)
// would be turned over, and neither check accepts the flip.
TEST(PlainEdgeFlips, ANonConvexQuadrilateralIsNotOne) {
  io::MeshData square = testing::square_data();  // (0 1 2), (0 2 3)
  const std::vector<Cell> made{{0, 1, 3, MeshDb::kNone}, {3, 1, 2, MeshDb::kNone}};
  const std::array<std::uint32_t, 2> old{0, 1};
  {
    const MeshDb db = from_mesh_data(square);
    EXPECT_TRUE(is_plain_edge_flip(db, old, made));
    EXPECT_TRUE(full_check_accepts(db, old, made));
  }
  square.xyz[0] = 0.7;
  square.xyz[1] = 0.4;
  const MeshDb dart = from_mesh_data(square);
  EXPECT_FALSE(is_plain_edge_flip(dart, old, made));
  EXPECT_FALSE(full_check_accepts(dart, old, made));
}

TEST(PlainEdgeFlips, CellsOfTwoRegionsAreNotOne) {
  io::MeshData square = testing::square_data();
  square.model.push_back({{2, 2}, "other", {1}});
  square.cell_class[1] = {2, 2};
  const MeshDb db = from_mesh_data(square);
  const std::vector<Cell> made{{0, 1, 3, MeshDb::kNone}, {3, 1, 2, MeshDb::kNone}};
  const std::array<std::uint32_t, 2> old{0, 1};
  EXPECT_FALSE(is_plain_edge_flip(db, old, made));
  EXPECT_FALSE(full_check_accepts(db, old, made));
}

// With a facet on no cell in the mesh, the full check looks the new facet up: no shortcut.
TEST(PlainEdgeFlips, NoneWhileAFacetIsOnNoCell) {
  MeshDb db = from_mesh_data(testing::square_data());
  const std::vector<Cell> made{{0, 1, 3, MeshDb::kNone}, {3, 1, 2, MeshDb::kNone}};
  const std::array<std::uint32_t, 2> old{0, 1};
  EXPECT_TRUE(is_plain_edge_flip(db, old, made));
  const std::array<Handle, 2> diagonal{Handle::make(EntityType::vertex, 1, 1), Handle::make(EntityType::vertex, 1, 3)};
  db.create_facet(diagonal, 1);  // the other diagonal, on no cell
  ASSERT_EQ(db.facets_on_no_cell(), 1u);
  EXPECT_FALSE(is_plain_edge_flip(db, old, made));
  EXPECT_FALSE(full_check_accepts(db, old, made));
}

}  // namespace
}  // namespace meshswap::db
