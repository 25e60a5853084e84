// What a read does beside the mesh (io::ReadHooks): a measure on a second thread sees the
// cells oriented, its error is thrown once the checks pass, the checks' own error first;
// the facet sort handed on is that of the mesh returned.
#include <gtest/gtest.h>

#include <stdexcept>
#include <utility>

#include "io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {

using test::kuhn_box;
using test::signed_measure;

MeshData with_cell_0_inverted(MeshData m) {
  std::swap(m.cells[0], m.cells[1]);
  return m;
}

TEST(ReadHooks, TheMeasureBesideTheChecksSeesTheCellsOriented) {
  std::vector<std::uint32_t> seen;
  bool all_positive = false;
  const auto measure = [&](const MeshData& m) {
    seen.assign(m.cells.begin(), m.cells.end());
    all_positive = true;
    for (std::size_t c = 0; c < m.cell_count(); ++c) all_positive = all_positive && signed_measure(m, c) > 0;
  };
  ReadReport report;
  const MeshData out = checked_mesh(with_cell_0_inverted(kuhn_box(2, 2, 2)), "box", &report, {.beside_checks = measure});
  EXPECT_EQ(report.reoriented_cells, 1u);
  EXPECT_TRUE(all_positive);
  EXPECT_EQ(seen, out.cells);
}

TEST(ReadHooks, TheChecksErrorComesFirst) {
  MeshData m = kuhn_box(1, 1, 1);  // its bottom square is split by (0 3): (0 1 2) is no facet
  m.facets = {0, 1, 2};
  m.facet_class = {{2, 1}};
  m.model.push_back({{2, 1}, "", {}});
  const auto failing = [](const MeshData&) { throw std::runtime_error("the measure's own error"); };
  try {
    checked_mesh(m, "box", nullptr, {.beside_checks = failing});
    FAIL() << "the facet (0 1 2) on no cell was read";
  } catch (const MeshFileError& e) {
    EXPECT_EQ(e.file(), "box");
  }
}

TEST(ReadHooks, TheMeasuresErrorIsThrownOnceTheChecksPass) {
  const auto failing = [](const MeshData&) { throw std::runtime_error("the measure's own error"); };
  EXPECT_THROW(checked_mesh(kuhn_box(2, 1, 1), "box", nullptr, {.beside_checks = failing}), std::runtime_error);
}

TEST(ReadHooks, TheSortHandedOnIsOfTheMeshReturned) {
  CellFacetSort sort;
  const MeshData out = checked_mesh(with_cell_0_inverted(kuhn_box(2, 2, 1)), "box", nullptr, {.sort = &sort});
  ASSERT_EQ(sort.by_key.size(), 4 * out.cell_count());
  for (const auto& f : sort.by_key) {
    const auto v = detail::cell_facet_vertices(out, f.cell(), f.local());
    EXPECT_EQ(detail::facet_key(std::span(v.data(), 3)), f.key);
  }
}

}  // namespace
}  // namespace meshswap::io
