// The Python module's swap of arrays (swap_arrays), in C++: points lent in the layout the
// database keeps are read in place from the check to the table after the swap, never copied,
// and give the cells of owned points.
#include <gtest/gtest.h>

#include <vector>

#include "gen/random_cube.hpp"
#include "swap_arrays.hpp"

namespace meshswap::python {
namespace {

struct Arrays {
  std::vector<double> xyz;
  std::vector<std::int64_t> cells;
};

Arrays random_cube_arrays() {
  const io::MeshData m = gen::random_cube(400, 7);
  return {std::vector<double>(m.xyz.begin(), m.xyz.end()), std::vector<std::int64_t>(m.cells.begin(), m.cells.end())};
}

ArraySwapOptions quality_swap() {
  ArraySwapOptions o;
  o.criteria = {swap::Criterion::delaunay, swap::Criterion::max_min_sine};
  return o;
}

TEST(SwapArrays, LentPointsAreReadInPlaceToTheEnd) {
  const Arrays a = random_cube_arrays();
  const std::vector<double> before = a.xyz;
  const ArraySwapResult lent = swap_arrays(3, swap::Coordinates::borrowed(a.xyz), a.cells, {}, quality_swap());
  EXPECT_TRUE(lent.points_read_in_place);
  EXPECT_EQ(a.xyz, before) << "the lender's points are never written";
  EXPECT_NE(lent.cells, a.cells) << "the swap changed cells: the points were read through a real swap";

  const ArraySwapResult owned =
      swap_arrays(3, swap::LargeVector<double>(a.xyz.begin(), a.xyz.end()), a.cells, {}, quality_swap());
  EXPECT_FALSE(owned.points_read_in_place);
  EXPECT_EQ(owned.cells, lent.cells);
  EXPECT_EQ(owned.regions, lent.regions);
}

TEST(SwapArrays, LentPointsOnThreadsAreReadInPlaceToo) {
  const Arrays a = random_cube_arrays();
  ArraySwapOptions o = quality_swap();
  o.threads = 2;
  const ArraySwapResult lent = swap_arrays(3, swap::Coordinates::borrowed(a.xyz), a.cells, {}, o);
  EXPECT_TRUE(lent.points_read_in_place);
  const ArraySwapResult serial = swap_arrays(3, swap::Coordinates::borrowed(a.xyz), a.cells, {}, quality_swap());
  EXPECT_EQ(lent.cells, serial.cells);
}

}  // namespace
}  // namespace meshswap::python
