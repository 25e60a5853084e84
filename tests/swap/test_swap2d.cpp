// The 2D edge swap on the database's native view, checked against CGAL and against
// invariants that do not depend on the code under test.
#include <gtest/gtest.h>

#include "db/convert.hpp"
#include "db/native_view_2d.hpp"
#include "geometry/predicates.hpp"
#include "quality/angles.hpp"
#include "quality/delaunay.hpp"
#include "swap2d/edge_swapper.hpp"
#include "swap2d_meshes.hpp"
#include "validating_view.hpp"

namespace meshswap::testing {
namespace {

using db::MeshDb;
using db::NativeView2D;
using swap::Criterion;
using swap::EdgeSwapper2D;

static_assert(swap::EdgeSwapView2D<NativeView2D>);

using ValidatingView = Validating<NativeView2D>;

CellSet cell_set(const io::MeshData& d) {
  CellSet out;
  for (std::size_t c = 0; c < d.cell_count(); ++c) {
    std::array<std::uint32_t, 3> t{d.cells[3 * c], d.cells[3 * c + 1], d.cells[3 * c + 2]};
    std::sort(t.begin(), t.end());
    out.insert(t);
  }
  return out;
}

template <typename View = NativeView2D>
swap::SwapResult swap_all(MeshDb& db, Criterion criterion, bool recursion = true,
                          const swap::QualMeasure* user = nullptr) {
  View view(db, db.sets().root(), std::nullopt);
  EdgeSwapper2D<View> swapper(view, {criterion, user}, recursion);
  return swapper.swap_all();
}

struct RandomCase {
  io::MeshData mesh;
  CellSet delaunay;
};

RandomCase random_case(std::size_t n, unsigned seed) {
  const auto pts = random_points(n, seed);
  Triangulation tr(pts.begin(), pts.end());
  std::map<K::Point_2, std::uint32_t> index;
  RandomCase rc{mesh_of(tr, pts, index), {}};
  Delaunay dt(pts.begin(), pts.end());
  rc.delaunay = cells_of(dt, index);
  return rc;
}

TEST(Swap2D, DelaunaySwapGivesCgalsDelaunayTriangulation) {
  for (unsigned seed : {1u, 2u, 3u}) {
    for (std::size_t n : {50u, 400u, 3000u}) {
      RandomCase rc = random_case(n, seed);
      ASSERT_NE(cell_set(rc.mesh), rc.delaunay) << "the start must not be Delaunay already";
      MeshDb db = db::from_mesh_data(rc.mesh);
      ASSERT_TRUE(db.is_valid()) << db.problems().front();
      const auto result = swap_all(db, Criterion::delaunay);
      EXPECT_GT(result.swaps, 0u);
      EXPECT_EQ(cell_set(db::to_mesh_data(db)), rc.delaunay) << "seed " << seed << " n " << n;
      EXPECT_TRUE(db.is_valid());
    }
  }
}

TEST(Swap2D, WithoutRecursionPassesReachTheSameTriangulation) {
  RandomCase rc = random_case(800, 5);
  MeshDb db = db::from_mesh_data(rc.mesh);
  const auto result = swap_all(db, Criterion::delaunay, /*recursion=*/false);
  EXPECT_GT(result.passes, 2u);
  EXPECT_EQ(cell_set(db::to_mesh_data(db)), rc.delaunay);
}

// Records what the swap asks of the view: how often it lists the edges, and every edge whose
// scope it looks at, which it does once for each live edge it visits (after is_live).
class PassWatching : public NativeView2D {
 public:
  using NativeView2D::NativeView2D;
  swap::LargeVector<Edge> edges_in_scope() {
    ++listed;
    return NativeView2D::edges_in_scope();
  }
  bool in_scope(Edge e) const {
    asked.push_back(e);
    return NativeView2D::in_scope(e);
  }
  void pass_ended() { pass_ends.push_back(asked.size()); }
  int listed = 0;
  mutable std::vector<Edge> asked;
  std::vector<std::size_t> pass_ends;  // places in asked, as pass_ended() heard them
};

std::vector<db::Handle> sorted(std::vector<db::Handle> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// Without recursion an edge goes only when it is swapped itself, as it is visited, and the
// diagonal a swap makes waits for the next pass: so each pass visits exactly the edges live
// when it starts. The later passes take them from the pass before, not from the view.
TEST(Swap2D, EachLaterPassVisitsTheLiveEdgesOnceWithoutListingThemAgain) {
  RandomCase rc = random_case(800, 5);
  MeshDb db = db::from_mesh_data(rc.mesh);
  PassWatching view(db, db.sets().root(), std::nullopt);
  NativeView2D lister(db, db.sets().root(), std::nullopt);  // lists the live edges at pass ends
  const auto live_now = [&] {
    const auto all = lister.edges_in_scope();
    return sorted(std::vector<db::Handle>(all.begin(), all.end()));
  };
  std::vector<std::vector<db::Handle>> live_at_start{live_now()};
  std::vector<std::size_t> pass_ends{0};  // places in view.asked
  EdgeSwapper2D<PassWatching> swapper(view, {Criterion::delaunay, nullptr}, /*recursion=*/false);
  const auto result = swapper.swap_all([&](const swap::SwapResult& so_far) {
    if (so_far.passes != live_at_start.size()) return;  // not a pass's end
    pass_ends.push_back(view.asked.size());
    live_at_start.push_back(live_now());
  });
  ASSERT_GT(result.passes, 2u);
  ASSERT_EQ(pass_ends.size(), result.passes + 1);
  EXPECT_EQ(view.listed, 1);
  EXPECT_EQ(view.pass_ends, std::vector<std::size_t>(pass_ends.begin() + 1, pass_ends.end()));
  EXPECT_EQ(cell_set(db::to_mesh_data(db)), rc.delaunay);
  const auto visited_in = [&](std::size_t pass) {
    return std::vector<db::Handle>(view.asked.begin() + static_cast<std::ptrdiff_t>(pass_ends[pass]),
                                   view.asked.begin() + static_cast<std::ptrdiff_t>(pass_ends[pass + 1]));
  };
  for (std::size_t pass = 0; pass < result.passes; ++pass) {
    EXPECT_EQ(sorted(visited_in(pass)), live_at_start[pass]) << "pass " << pass + 1;
  }
  // The order: the edges the pass before visited that are still live, in its order, first.
  for (std::size_t pass = 1; pass < result.passes; ++pass) {
    const std::vector<db::Handle> before = visited_in(pass - 1), now = visited_in(pass);
    std::vector<db::Handle> kept;
    for (db::Handle e : before) {
      if (std::binary_search(live_at_start[pass].begin(), live_at_start[pass].end(), e)) kept.push_back(e);
    }
    ASSERT_LE(kept.size(), now.size());
    EXPECT_TRUE(std::equal(kept.begin(), kept.end(), now.begin())) << "pass " << pass + 1;
    EXPECT_LT(kept.size(), now.size()) << "pass " << pass + 1 << " has the diagonals the one before made";
  }
}

TEST(Swap2D, ValidAfterEverySwapAndSecondCallSwapsNothing) {
  RandomCase rc = random_case(150, 9);
  for (Criterion c : {Criterion::delaunay, Criterion::max_min_sine, Criterion::min_max_angle}) {
    MeshDb db = db::from_mesh_data(rc.mesh);
    EXPECT_GT(swap_all<ValidatingView>(db, c).swaps, 0u) << swap::criterion_name(c);
    EXPECT_EQ(swap_all(db, c).swaps, 0u) << swap::criterion_name(c);
  }
}

double worst_min_sine(const io::MeshData& d) {
  double worst = 1;
  for (std::size_t c = 0; c < d.cell_count(); ++c) {
    worst = std::min(worst, quality::triangle_min_sine(&d.xyz[3 * d.cells[3 * c]], &d.xyz[3 * d.cells[3 * c + 1]],
                                                       &d.xyz[3 * d.cells[3 * c + 2]]));
  }
  return worst;
}

TEST(Swap2D, MaxMinSineNeverLowersTheWorstTriangle) {
  RandomCase rc = random_case(1000, 4);
  MeshDb db = db::from_mesh_data(rc.mesh);
  EXPECT_GT(swap_all(db, Criterion::max_min_sine).swaps, 0u);
  EXPECT_GT(worst_min_sine(db::to_mesh_data(db)), worst_min_sine(rc.mesh));
}

/// A worsening user measure: the swap keeps the worst cell as bad as it can.
class Worsening : public swap::QualMeasure {
 public:
  double calc_quality(std::span<const std::array<double, 3>> t) const override {
    ++calls;
    return quality::triangle_min_sine(t[0].data(), t[1].data(), t[2].data());
  }
  bool should_minimize() const override { return true; }  // "better" = a larger worst sine... inverted
  mutable std::size_t calls = 0;
};

TEST(Swap2D, UserMeasureIsCalledAndObeyed) {
  RandomCase rc = random_case(600, 6);
  MeshDb good = db::from_mesh_data(rc.mesh);
  swap_all(good, Criterion::delaunay);
  const double before = worst_min_sine(db::to_mesh_data(good));
  Worsening measure;
  EXPECT_GT(swap_all(good, Criterion::user, true, &measure).swaps, 0u);
  EXPECT_GT(measure.calls, 0u);
  EXPECT_LT(worst_min_sine(db::to_mesh_data(good)), before);  // minimizing the max of sines degrades
  EXPECT_TRUE(good.is_valid());
}

TEST(Swap2D, SameInputSameOutput) {
  RandomCase rc = random_case(700, 8);
  MeshDb a = db::from_mesh_data(rc.mesh), b = db::from_mesh_data(rc.mesh);
  swap_all(a, Criterion::max_min_sine);
  swap_all(b, Criterion::max_min_sine);
  const io::MeshData da = db::to_mesh_data(a), dbb = db::to_mesh_data(b);
  EXPECT_EQ(da.cells, dbb.cells);
  EXPECT_EQ(da.facets, dbb.facets);
}

TEST(Swap2D, OnlyEdgesOfTheSetOrTagAreSwapped) {
  RandomCase rc = random_case(500, 10);
  MeshDb db = db::from_mesh_data(rc.mesh);
  // Tag the edges whose both ends lie at x < 0; nothing at x > 0.2 may change.
  const db::TagId tag = db.tags().create("swap_me", db::TagType::integer, 1);
  for (std::uint32_t f = 0; f < db.facet_slots().size(); ++f) {
    const auto& v = db.facet_vertices(f);
    const std::int32_t value = db.vertex_xyz(v[0])[0] < 0 && db.vertex_xyz(v[1])[0] < 0;
    db.tags().set(tag, db.facet_slots().handle(f), db::TagType::integer, std::as_bytes(std::span(&value, 1)), "test");
  }
  auto right_side = [](const io::MeshData& d) {
    CellSet out;
    for (const auto& t : cell_set(d)) {
      if (d.xyz[3 * t[0]] > 0.2 && d.xyz[3 * t[1]] > 0.2 && d.xyz[3 * t[2]] > 0.2) out.insert(t);
    }
    return out;
  };
  const CellSet untouched = right_side(rc.mesh);
  NativeView2D view(db, db.sets().root(), tag);
  EdgeSwapper2D<NativeView2D> swapper(view, {Criterion::delaunay, nullptr}, true);
  EXPECT_GT(swapper.swap_all().swaps, 0u);
  EXPECT_EQ(right_side(db::to_mesh_data(db)), untouched);
  EXPECT_EQ(swapper.swap_all().swaps, 0u);
  EXPECT_TRUE(db.is_valid());
}

std::set<std::pair<std::uint32_t, std::uint32_t>> listed_edges(const io::MeshData& d) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t i = 0; i < d.facet_count(); ++i) {
    out.insert({std::min(d.facets[2 * i], d.facets[2 * i + 1]), std::max(d.facets[2 * i], d.facets[2 * i + 1])});
  }
  return out;
}

std::map<io::ModelRef, double> region_areas(const io::MeshData& d) {
  std::map<io::ModelRef, double> out;
  for (std::size_t c = 0; c < d.cell_count(); ++c) {
    const double* a = &d.xyz[3 * d.cells[3 * c]];
    const double* b = &d.xyz[3 * d.cells[3 * c + 1]];
    const double* p = &d.xyz[3 * d.cells[3 * c + 2]];
    out[d.cell_class[c]] += 0.5 * ((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]));
  }
  return out;
}

TEST(Swap2D, InterfacesAndBoundaryStayAndRegionsKeepTheirArea) {
  const io::MeshData start = two_material_mesh_with_hole(2000, 11);
  for (Criterion c : {Criterion::delaunay, Criterion::max_min_sine, Criterion::min_max_angle}) {
    MeshDb db = db::from_mesh_data(start);
    ASSERT_TRUE(db.is_valid()) << db.problems().front();
    EXPECT_GT(swap_all(db, c).swaps, 0u);
    ASSERT_TRUE(db.is_valid()) << db.problems().front();
    const io::MeshData end = db::to_mesh_data(db);
    EXPECT_EQ(listed_edges(end), listed_edges(start));
    EXPECT_EQ(end.cell_count(), start.cell_count());
    const auto before = region_areas(start), after = region_areas(end);
    ASSERT_EQ(before.size(), 2u);
    for (const auto& [region, area] : before) EXPECT_NEAR(after.at(region), area, 1e-12);
    if (c == Criterion::delaunay) {
      // Every interior edge of one region is locally Delaunay (checked region by region, by
      // the independent counter of quality/).
      for (int r : {1, 2}) {
        std::vector<std::uint32_t> cells;
        for (std::size_t k = 0; k < end.cell_count(); ++k) {
          if (end.cell_class[k].tag == r) cells.insert(cells.end(), &end.cells[3 * k], &end.cells[3 * k] + 3);
        }
        EXPECT_EQ(quality::count_non_delaunay_facets(2, end.xyz, cells), 0u) << "region " << r;
      }
    }
  }
}

}  // namespace
}  // namespace meshswap::testing
