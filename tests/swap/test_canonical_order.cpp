// The kernels' order of work comes from the mesh alone (swap3d/swap_view_3d.hpp): the same
// vertices and cells, handed to the database in another order — cells shuffled, each cell's
// vertices rotated (an even permutation, so still positive), the boundary facets listed
// backwards — give the database other slots, other handles and another order of listing, and
// must give the same output cells and classification. So must a view of a database that
// stores no faces (derived_key_view.hpp).
#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

#include "cells_and_facets.hpp"
#include "db/convert.hpp"
#include "db/native_view_2d.hpp"
#include "db/native_view_3d.hpp"
#include "gen/random_cube.hpp"
#include "swap2d/edge_swapper.hpp"
#include "swap2d_meshes.hpp"
#include "swap3d/swapper3d.hpp"
#include "derived_key_view.hpp"
#include "two_region_cube.hpp"

namespace meshswap::testing {
namespace {

using db::MeshDb;
using swap::Criterion;

/// The same mesh listed otherwise: cells in a shuffled order, each cell's vertices rotated
/// (3D: the first three, an even permutation; 2D: all three), the listed facets reversed.
io::MeshData relisted(const io::MeshData& d, unsigned seed) {
  const std::size_t per = static_cast<std::size_t>(d.dim + 1);
  std::vector<std::size_t> order(d.cell_count());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), std::mt19937(seed));
  io::MeshData out = d;
  out.cells.clear();
  out.cell_class.clear();
  for (std::size_t c : order) {
    const std::uint32_t* t = &d.cells[per * c];
    out.cells.insert(out.cells.end(), {t[1], t[2], t[0]});
    if (per == 4) out.cells.push_back(t[3]);
    out.cell_class.push_back(d.cell_class[c]);
  }
  const std::size_t fper = static_cast<std::size_t>(d.dim);
  out.facets.clear();
  out.facet_class.clear();
  for (std::size_t f = d.facet_count(); f-- > 0;) {
    out.facets.insert(out.facets.end(), d.facets.begin() + static_cast<std::ptrdiff_t>(fper * f),
                      d.facets.begin() + static_cast<std::ptrdiff_t>(fper * (f + 1)));
    out.facet_class.push_back(d.facet_class[f]);
  }
  return out;
}

template <typename View = db::NativeView3D>
CellsAndFacets swapped_3d(const io::MeshData& start, Criterion c, bool blocks, bool recursion = true) {
  MeshDb db = db::from_mesh_data(start);
  View view = [&] {
    if constexpr (std::is_same_v<View, db::NativeView3D>) {
      return View(db, db.sets().root(), std::nullopt);
    } else {
      return View(db);
    }
  }();
  swap::Swap3DSettings settings;
  settings.choice = {c, nullptr};
  settings.boundary_mutable = true;
  settings.recursion = recursion;
  if (blocks) {
    settings.faces_per_block = 64;
    settings.blocked_from_faces = 0;
  }
  swap::Swapper3D<View> swapper(view, settings);
  EXPECT_GT(swapper.swap_all().swaps, 0u) << "the test needs a mesh with swaps to make";
  if constexpr (requires { view.reused_ids(); }) {
    EXPECT_GT(view.reused_ids(), 0u) << "no cell id was reused";
  }
  EXPECT_TRUE(db.is_valid());
  return as_sets(db::to_mesh_data(db));
}

CellsAndFacets swapped_2d(const io::MeshData& start, Criterion c, bool recursion) {
  MeshDb db = db::from_mesh_data(start);
  db::NativeView2D view(db, db.sets().root(), std::nullopt);
  swap::EdgeSwapper2D<db::NativeView2D> swapper(view, {c, nullptr}, recursion);
  EXPECT_GT(swapper.swap_all().swaps, 0u) << "the test needs a mesh with swaps to make";
  return as_sets(db::to_mesh_data(db));
}

constexpr Criterion kCriteria[] = {Criterion::delaunay, Criterion::max_min_sine, Criterion::min_max_angle};

/// check(start, criterion, blocks, what) for a random cube and the two-region cube of
/// `points` points (their seeds given), under every criterion, whole and in blocks.
template <typename Check>
void for_every_3d_case(std::size_t points, std::uint64_t cube_seed, std::uint64_t two_region_seed, Check check) {
  for (const auto& [name, start] :
       {std::pair<std::string, io::MeshData>{"random cube", gen::random_cube(points, cube_seed)},
        {"two-region cube", two_region_cube(points, two_region_seed)}}) {
    for (Criterion c : kCriteria) {
      for (bool blocks : {false, true}) {
        check(start, c, blocks, name + ", " + swap::criterion_name(c) + (blocks ? ", in blocks" : ""));
      }
    }
  }
}

TEST(CanonicalOrder, A3DMeshListedOtherwiseSwapsToTheSameCells) {
  for_every_3d_case(400, 5, 7, [](const io::MeshData& start, Criterion c, bool blocks, const std::string& what) {
    const io::MeshData other = relisted(start, 11);
    ASSERT_NE(start.cells, other.cells);
    ASSERT_TRUE(as_sets(start) == as_sets(other)) << "the same mesh";
    EXPECT_TRUE(swapped_3d(start, c, blocks) == swapped_3d(other, c, blocks)) << what;
  });
}

// A database that stores no faces and reuses a deleted cell's id (derived_key_view.hpp) swaps
// to the cells ours gives.
TEST(CanonicalOrder, ADatabaseWithoutStoredFacesSwapsToTheSameCells) {
  static_assert(swap::SwapView3D<DerivedKeyView3D>);
  for_every_3d_case(300, 9, 4, [](const io::MeshData& start, Criterion c, bool blocks, const std::string& what) {
    EXPECT_TRUE(swapped_3d(start, c, blocks) == swapped_3d<DerivedKeyView3D>(start, c, blocks)) << what;
    if (!blocks) {
      EXPECT_TRUE(swapped_3d(start, c, false, false) == swapped_3d<DerivedKeyView3D>(start, c, false, false))
          << what << ", no recursion";
    }
  });
}

TEST(CanonicalOrder, A2DMeshListedOtherwiseSwapsToTheSameCells) {
  const io::MeshData start = two_material_mesh_with_hole(300, 3);
  const io::MeshData other = relisted(start, 13);
  ASSERT_NE(start.cells, other.cells);
  ASSERT_TRUE(as_sets(start) == as_sets(other)) << "the same mesh";
  for (Criterion c : kCriteria) {
    for (bool recursion : {true, false}) {
      EXPECT_TRUE(swapped_2d(start, c, recursion) == swapped_2d(other, c, recursion))
          << swap::criterion_name(c) << (recursion ? "" : ", no recursion");
    }
  }
}

}  // namespace
}  // namespace meshswap::testing
