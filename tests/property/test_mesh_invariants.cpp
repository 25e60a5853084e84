// The property tests' checker catches what it claims to: each kind of damage a swap must not
// do, done by hand to a random mesh, is reported.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mesh_invariants.hpp"
#include "random_meshes.hpp"

namespace meshswap::testing {
namespace {

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(what) != std::string::npos; });
}

std::vector<std::string> damage(const io::MeshData& start, void (*edit)(io::MeshData&), bool fixed_boundary = true) {
  io::MeshData d = start;
  edit(d);
  return swap_broke(invariants_of(start), invariants_of(d), fixed_boundary);
}

TEST(MeshInvariants, AnUntouchedMeshBreaksNothing) {
  for (const io::MeshData& m : {random_cube_mesh(1, 2), random_square_mesh(1, 2)}) {
    EXPECT_TRUE(invariants_of(m).problems.empty()) << invariants_of(m).problems.front();
    EXPECT_TRUE(swap_broke(invariants_of(m), invariants_of(m), true).empty());
    EXPECT_TRUE(swap_broke(invariants_of(m), invariants_of(m), false).empty());
  }
}

TEST(MeshInvariants, EachKindOfDamageIsReported) {
  for (const io::MeshData& m : {random_cube_mesh(2, 2), random_square_mesh(2, 2)}) {
    SCOPED_TRACE(describe(m));
    EXPECT_TRUE(mentions(damage(m, [](io::MeshData& d) { std::swap(d.cells[0], d.cells[1]); }), "inverted"));
    EXPECT_TRUE(mentions(damage(m, [](io::MeshData& d) { d.xyz[d.xyz.size() - 3] += 1e-9; }), "moved"));
    EXPECT_TRUE(mentions(damage(m, [](io::MeshData& d) { d.vertex_class.back() = {d.dim, 99}; }), "vertex changed"));
    // One cell to the other region.
    EXPECT_TRUE(mentions(damage(m, [](io::MeshData& d) { d.cell_class[0].tag = 3 - d.cell_class[0].tag; }),
                         "volume of region"));
    // A listed facet forgotten: a boundary or interface facet is no longer classified.
    EXPECT_TRUE(mentions(damage(m, [](io::MeshData& d) {
                           d.facets.resize(d.facets.size() - static_cast<std::size_t>(d.dim));
                           d.facet_class.pop_back();
                         }),
                         "is not listed"));
    // A boundary facet on another model face.
    auto other_face = [](io::MeshData& d) {
      for (std::size_t f = 0; f < d.facet_count(); ++f) {
        if (d.facet_class[f] != d.facet_class[0]) {
          d.facet_class[0] = d.facet_class[f];
          return;
        }
      }
    };
    EXPECT_TRUE(mentions(damage(m, other_face, true), "boundary facets changed") ||
                mentions(damage(m, other_face, true), "interface facets changed"));
    EXPECT_FALSE(damage(m, other_face, false).empty());
  }
}

}  // namespace
}  // namespace meshswap::testing
