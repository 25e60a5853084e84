// One hand-built configuration per 3D swap kind, with the answer worked out by hand.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include <gtest/gtest.h>

#include "db/convert.hpp"
#include "db/native_view_3d.hpp"
#include "geometry/predicates.hpp"
#include "quality/angles.hpp"
#include "swap3d/swapper3d.hpp"

namespace meshswap::testing {
namespace {

using Point = std::array<double, 3>;
using Tet = std::array<std::uint32_t, 4>;
using Triangle = std::array<std::uint32_t, 3>;

/// One region (3,1); every boundary face on the model face (2, face_tag(its three points)).
io::MeshData make_mesh(const std::vector<Point>& pts, std::vector<Tet> tets,
                       const std::function<int(const Point&, const Point&, const Point&)>& face_tag) {
  io::MeshData d;
  d.dim = 3;
  for (const Point& p : pts) d.xyz.insert(d.xyz.end(), p.begin(), p.end());
  d.vertex_class.assign(pts.size(), {3, 1});
  std::map<Triangle, std::vector<Triangle>> faces;  // sorted -> oriented, one per cell
  for (Tet& t : tets) {
    if (geom::orient3d(pts[t[0]].data(), pts[t[1]].data(), pts[t[2]].data(), pts[t[3]].data()) < 0) std::swap(t[2], t[3]);
    d.cells.insert(d.cells.end(), t.begin(), t.end());
    d.cell_class.push_back({3, 1});
    for (const Triangle& f : {Triangle{t[1], t[2], t[3]}, Triangle{t[0], t[3], t[2]}, Triangle{t[0], t[1], t[3]},
                              Triangle{t[0], t[2], t[1]}}) {
      Triangle key = f;
      std::sort(key.begin(), key.end());
      faces[key].push_back(f);
    }
  }
  std::map<int, bool> tags;
  for (const auto& [key, sides] : faces) {
    if (sides.size() != 1) continue;
    const Triangle& f = sides[0];
    const int tag = face_tag(pts[f[0]], pts[f[1]], pts[f[2]]);
    d.facets.insert(d.facets.end(), f.begin(), f.end());
    d.facet_class.push_back({2, tag});
    tags[tag] = true;
    for (std::uint32_t v : f) d.vertex_class[v] = {2, tag};
  }
  for (const auto& [tag, _] : tags) d.model.push_back({{2, tag}, "", {}});
  d.model.push_back({{3, 1}, "", {}});
  return d;
}

int one_face(const Point&, const Point&, const Point&) { return 1; }
int bottom_or_side(const Point& a, const Point& b, const Point& c) { return a[2] == 0 && b[2] == 0 && c[2] == 0 ? 1 : 2; }

swap::Swap3DResult run(db::MeshDb& db, swap::Criterion c, bool boundary_mutable) {
  db::NativeView3D view(db, db.sets().root(), std::nullopt);
  swap::Swap3DSettings s;
  s.choice = {c, nullptr};
  s.boundary_mutable = boundary_mutable;
  swap::Swapper3D<db::NativeView3D> swapper(view, s);
  return swapper.swap_all();
}

bool has_cell(const io::MeshData& d, Tet t) {
  std::sort(t.begin(), t.end());
  for (std::size_t c = 0; c < d.cell_count(); ++c) {
    Tet u{d.cells[4 * c], d.cells[4 * c + 1], d.cells[4 * c + 2], d.cells[4 * c + 3]};
    std::sort(u.begin(), u.end());
    if (u == t) return true;
  }
  return false;
}

// Two slivers on the triangle a b c, apexes d just above and e just below its inside: the
// sphere through a b c d holds e, and the segment d e crosses the triangle -> 2-3.
TEST(Swap3DKinds, TwoThreeAcrossAFlatPair) {
  const std::vector<Point> pts{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 0.05}, {0.3, 0.3, -0.05}};
  for (swap::Criterion c : {swap::Criterion::delaunay, swap::Criterion::max_min_sine}) {
    db::MeshDb db = db::from_mesh_data(make_mesh(pts, {{0, 1, 2, 3}, {0, 1, 2, 4}}, one_face));
    const auto r = run(db, c, false);
    ASSERT_TRUE(db.is_valid()) << db.problems().front();
    EXPECT_EQ(r.by_kind.at("2-3"), 1u) << swap::criterion_name(c);
    const io::MeshData out = db::to_mesh_data(db);
    EXPECT_EQ(out.cell_count(), 3u);
    for (Tet t : {Tet{0, 1, 3, 4}, Tet{1, 2, 3, 4}, Tet{2, 0, 3, 4}}) EXPECT_TRUE(has_cell(out, t));
  }
}

// Three tets around a long vertical edge d e through a small triangle a b c: the sphere of
// one tet holds the far apex -> 3-2 removes the edge.
TEST(Swap3DKinds, ThreeTwoRemovesALongEdge) {
  const std::vector<Point> pts{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1}, {0.3, 0.3, -1}};
  db::MeshDb db = db::from_mesh_data(make_mesh(pts, {{0, 1, 3, 4}, {1, 2, 3, 4}, {2, 0, 3, 4}}, one_face));
  const auto r = run(db, swap::Criterion::delaunay, false);
  ASSERT_TRUE(db.is_valid()) << db.problems().front();
  EXPECT_EQ(r.by_kind.at("3-2"), 1u);
  const io::MeshData out = db::to_mesh_data(db);
  EXPECT_EQ(out.cell_count(), 2u);
  EXPECT_TRUE(has_cell(out, {0, 1, 2, 3}));
  EXPECT_TRUE(has_cell(out, {0, 1, 2, 4}));
}

// A thin kite p d q e in the plane z = 0 (long diagonal p q), one apex r above: in the plane,
// e is inside the circle of p q d, so with a mutable boundary the diagonal flips to d e (2-2);
// with a fixed boundary nothing happens.
TEST(Swap3DKinds, TwoTwoFlipsACoplanarBoundaryDiagonal) {
  const std::vector<Point> pts{{0, 0, 0}, {2, 0, 0}, {1, -0.2, 0}, {1, 0.2, 0}, {1, 0, 1}};  // p q d e r
  const io::MeshData start = make_mesh(pts, {{0, 1, 4, 2}, {0, 1, 4, 3}}, bottom_or_side);
  db::MeshDb fixed = db::from_mesh_data(start);
  EXPECT_EQ(run(fixed, swap::Criterion::delaunay, false).swaps, 0u);
  db::MeshDb db = db::from_mesh_data(start);
  const auto r = run(db, swap::Criterion::delaunay, true);
  ASSERT_TRUE(db.is_valid()) << db.problems().front();
  EXPECT_EQ(r.by_kind.at("2-2"), 1u);
  const io::MeshData out = db::to_mesh_data(db);
  EXPECT_TRUE(has_cell(out, {2, 3, 4, 0}));
  EXPECT_TRUE(has_cell(out, {2, 3, 4, 1}));
}

// The same kite inside the mesh, with apexes above and below: four tets around p q -> 4-4.
TEST(Swap3DKinds, FourFourFlipsAnInteriorCoplanarDiagonal) {
  const std::vector<Point> pts{{0, 0, 0}, {2, 0, 0}, {1, -0.2, 0}, {1, 0.2, 0}, {1, 0, 1}, {1, 0, -1}};
  db::MeshDb db = db::from_mesh_data(make_mesh(pts, {{0, 1, 4, 2}, {0, 1, 4, 3}, {0, 1, 5, 2}, {0, 1, 5, 3}}, one_face));
  const auto r = run(db, swap::Criterion::delaunay, false);
  ASSERT_TRUE(db.is_valid()) << db.problems().front();
  EXPECT_EQ(r.by_kind.at("4-4"), 1u);
  const io::MeshData out = db::to_mesh_data(db);
  for (Tet t : {Tet{2, 3, 4, 0}, Tet{2, 3, 4, 1}, Tet{2, 3, 5, 0}, Tet{2, 3, 5, 1}}) EXPECT_TRUE(has_cell(out, t));
}

// Five tets around the edge s n; r_2 and r_3 are 5 degrees apart (a sliver); the ring spans 200 degrees from r_0 to r_2, so the face
// (s, n, r_1) points beyond the edge (N32 with N = 5) and leads to an edge swap. Whether a
// swap helps is worked out here by brute force over the pentagon's five fan triangulations.
TEST(Swap3DKinds, EdgeSwapOfFiveTets) {
  std::vector<Point> pts{{0, 0, -0.3}, {0, 0, 0.3}};  // s n
  for (double deg : {0.0, 100.0, 200.0, 205.0, 300.0}) {
    const double t = deg * 3.14159265358979 / 180;
    pts.push_back({std::cos(t), std::sin(t), 0.0});
  }
  std::vector<Tet> tets;
  for (std::uint32_t i = 0; i < 5; ++i) tets.push_back({0, 1, 2 + i, 2 + (i + 1) % 5});
  auto sine = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    return quality::tet_min_sine(pts[a].data(), pts[b].data(), pts[c].data(), pts[d].data());
  };
  double old_worst = 1, best_new = 0;
  for (const Tet& t : tets) old_worst = std::min(old_worst, sine(t[0], t[1], t[2], t[3]));
  for (std::uint32_t apex = 0; apex < 5; ++apex) {  // the fan from ring vertex `apex`
    double worst = 1;
    for (std::uint32_t k = 1; k <= 3; ++k) {
      const std::uint32_t a = 2 + apex, b = 2 + (apex + k) % 5, c = 2 + (apex + k + 1) % 5;
      worst = std::min({worst, sine(a, b, c, 0), sine(a, b, c, 1)});
    }
    best_new = std::max(best_new, worst);
  }
  ASSERT_GT(best_new, old_worst + 1e-6) << "the configuration must be worth swapping";
  db::MeshDb db = db::from_mesh_data(make_mesh(pts, tets, one_face));
  const auto r = run(db, swap::Criterion::max_min_sine, false);
  ASSERT_TRUE(db.is_valid()) << db.problems().front();
  ASSERT_EQ(r.by_kind.count("edge-5"), 1u);
  EXPECT_EQ(r.by_kind.at("edge-5"), 1u);
  const io::MeshData out = db::to_mesh_data(db);
  EXPECT_EQ(out.cell_count(), 6u);
  double new_worst = 1;
  for (std::size_t c = 0; c < out.cell_count(); ++c) {
    new_worst = std::min(new_worst, sine(out.cells[4 * c], out.cells[4 * c + 1], out.cells[4 * c + 2], out.cells[4 * c + 3]));
  }
  EXPECT_NEAR(new_worst, best_new, 1e-12);  // the best of the five
}

}  // namespace
}  // namespace meshswap::testing
