// cell_facets_by_key (a counting sort by the smallest vertex, then small sorts) against one
// std::sort of the same entries by (key, cell), on cells of random distinct vertices: many
// facets shared by two or more cells, and buckets of every size, empty ones included.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "io/cell_facets.hpp"

namespace meshswap::io::detail {
namespace {

MeshData random_cells(int dim, std::size_t vertices, std::size_t cells, unsigned seed) {
  MeshData mesh;
  mesh.dim = dim;
  mesh.xyz.assign(3 * vertices, 0.0);
  std::mt19937 random(seed);
  std::uniform_int_distribution<std::uint32_t> vertex(0, static_cast<std::uint32_t>(vertices - 1));
  for (std::size_t c = 0; c < cells; ++c) {
    std::vector<std::uint32_t> v;
    while (v.size() < static_cast<std::size_t>(dim + 1)) {
      const std::uint32_t x = vertex(random);
      if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
    }
    mesh.cells.insert(mesh.cells.end(), v.begin(), v.end());
  }
  return mesh;
}

std::vector<CellFacet> by_one_sort(const MeshData& mesh) {
  std::vector<CellFacet> out;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    for (int f = 0; f <= mesh.dim; ++f) {
      const auto v = cell_facet_vertices(mesh, c, f);
      out.push_back(CellFacet::of(facet_key(std::span(v.data(), static_cast<std::size_t>(mesh.dim))), static_cast<std::uint32_t>(c), f));
    }
  }
  std::sort(out.begin(), out.end(), [](const CellFacet& a, const CellFacet& b) {
    return a.key != b.key ? a.key < b.key : a.cell() < b.cell();
  });
  return out;
}

void expect_same(const CellFacets& got, const std::vector<CellFacet>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].key, want[i].key) << i;
    ASSERT_EQ(got[i].cell(), want[i].cell()) << i;
    ASSERT_EQ(got[i].local(), want[i].local()) << i;
  }
}

TEST(CellFacetsByKey, TetsComeInTheOrderOfOneSortByKeyThenCell) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const MeshData mesh = random_cells(3, 60, 3000, seed);  // ~200 cells per vertex: long buckets
    expect_same(cell_facets_by_key(mesh), by_one_sort(mesh));
  }
  const MeshData sparse = random_cells(3, 5000, 300, 9);  // most buckets empty
  expect_same(cell_facets_by_key(sparse), by_one_sort(sparse));
}

TEST(CellFacetsByKey, TrianglesComeInTheOrderOfOneSortByKeyThenCell) {
  const MeshData mesh = random_cells(2, 40, 2000, 4);
  expect_same(cell_facets_by_key(mesh), by_one_sort(mesh));
}

TEST(CellFacetsByKey, AVertexPastTheLastIsACallersBugAndThrows) {
  MeshData mesh = random_cells(3, 10, 5, 1);
  for (std::uint32_t i = 0; i < 4; ++i) mesh.cells[4 + i] = 10 + i;  // cell 1: every vertex past the last
  EXPECT_THROW(cell_facets_by_key(mesh), std::out_of_range);
}

// From 2^17 cells the work is shared among threads (ranges of cells, then of buckets), on
// any machine with more than one processor: the same order as one sort.
TEST(CellFacetsByKey, ALargeMeshSortedOnThreadsComesInTheOrderOfOneSort) {
  const MeshData tets = random_cells(3, 40000, std::size_t{1} << 18, 5);
  expect_same(cell_facets_by_key(tets), by_one_sort(tets));
  const MeshData triangles = random_cells(2, 90000, (std::size_t{1} << 17) + 3, 6);
  expect_same(cell_facets_by_key(triangles), by_one_sort(triangles));
}

TEST(CellFacetsByKey, AVertexPastTheLastInALateRangeOfALargeMeshThrows) {
  MeshData mesh = random_cells(3, 40000, std::size_t{1} << 18, 7);
  for (std::uint32_t i = 1; i <= 4; ++i) mesh.cells[mesh.cells.size() - i] = 40000 + i;  // the last cell, in the last range
  EXPECT_THROW(cell_facets_by_key(mesh), std::out_of_range);
}

}  // namespace
}  // namespace meshswap::io::detail
