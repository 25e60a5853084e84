// The 3D face and edge swaps on the database's native view, checked against invariants that
// do not depend on the code under test (validity, volume, boundary, regions).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "db/convert.hpp"
#include "db/native_view_3d.hpp"
#include "gen/random_cube.hpp"
#include "geometry/predicates.hpp"
#include "io/mesh_io.hpp"
#include "quality/summary.hpp"
#include "swap3d/swapper3d.hpp"
#include "two_region_cube.hpp"
#include "validating_view.hpp"

namespace meshswap::testing {
namespace {

using db::MeshDb;
using db::NativeView3D;
using swap::Criterion;

static_assert(swap::SwapView3D<NativeView3D>);

using ValidatingView3D = Validating<NativeView3D>;

template <typename View = NativeView3D>
swap::Swap3DResult swap_all(MeshDb& db, Criterion c, bool boundary_mutable = true, int max_ring = 7) {
  View view(db, db.sets().root(), std::nullopt);
  swap::Swap3DSettings settings;
  settings.choice = {c, nullptr};
  settings.boundary_mutable = boundary_mutable;
  settings.max_edge_ring = max_ring;
  swap::Swapper3D<View> swapper(view, settings);
  return swapper.swap_all();
}

double volume(const double* a, const double* b, const double* c, const double* d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
               w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
}

std::map<io::ModelRef, double> region_volumes(const io::MeshData& d) {
  std::map<io::ModelRef, double> out;
  for (std::size_t c = 0; c < d.cell_count(); ++c) {
    const std::uint32_t* t = &d.cells[4 * c];
    out[d.cell_class[c]] += volume(&d.xyz[3 * t[0]], &d.xyz[3 * t[1]], &d.xyz[3 * t[2]], &d.xyz[3 * t[3]]);
  }
  return out;
}

/// Area of the listed facets per model face.
std::map<io::ModelRef, double> face_areas(const io::MeshData& d) {
  std::map<io::ModelRef, double> out;
  for (std::size_t f = 0; f < d.facet_count(); ++f) {
    const double* a = &d.xyz[3 * d.facets[3 * f]];
    const double* b = &d.xyz[3 * d.facets[3 * f + 1]];
    const double* c = &d.xyz[3 * d.facets[3 * f + 2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    out[d.facet_class[f]] += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  return out;
}

std::set<std::array<std::uint32_t, 3>> facet_set(const io::MeshData& d) {
  std::set<std::array<std::uint32_t, 3>> out;
  for (std::size_t f = 0; f < d.facet_count(); ++f) {
    std::array<std::uint32_t, 3> t{d.facets[3 * f], d.facets[3 * f + 1], d.facets[3 * f + 2]};
    std::sort(t.begin(), t.end());
    out.insert(t);
  }
  return out;
}

void expect_same_volumes(const std::map<io::ModelRef, double>& a, const std::map<io::ModelRef, double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [k, v] : a) EXPECT_NEAR(b.at(k), v, 1e-12 * std::abs(v)) << k.dim << " " << k.tag;
}

TEST(Swap3D, ValidAfterEverySwapOnASmallCube) {
  const io::MeshData start = gen::random_cube(150, 3);
  for (Criterion c : {Criterion::delaunay, Criterion::max_min_sine, Criterion::min_max_angle}) {
    MeshDb db = db::from_mesh_data(start);
    const auto r = swap_all<ValidatingView3D>(db, c);
    EXPECT_GT(r.swaps, 0u) << swap::criterion_name(c);
    EXPECT_FALSE(r.pass_limit_hit);
    EXPECT_EQ(swap_all(db, c).swaps, 0u) << "a second call swaps nothing";
  }
}

/// The worst tets' attack (multi-face removal, rings past the face passes' usual 7) on a
/// mesh checked whole after every swap; it leaves fewer bad tets than the face passes alone.
TEST(Swap3D, AttacksAreValidAfterEverySwapAndLeaveFewerBadTets) {
  const io::MeshData start = two_region_cube(350, 9);
  const auto run = [&](bool attack) {
    MeshDb db = db::from_mesh_data(start);
    ValidatingView3D view(db, db.sets().root(), std::nullopt);
    swap::Swap3DSettings settings;
    settings.choice = {Criterion::max_min_sine, nullptr};
    settings.boundary_mutable = true;
    settings.attack_worst = attack;
    const auto r = swap::Swapper3D<ValidatingView3D>(view, settings).swap_all();
    const io::MeshData end = db::to_mesh_data(db);
    expect_same_volumes(region_volumes(start), region_volumes(end));
    const auto q = quality::summarize_quality(3, end.xyz, end.cells);
    return std::pair{r, q.cells_min_below[2] + q.cells_max_above[0]};  // under 20 or over 150 degrees
  };
  const auto [attacked, bad_attacked] = run(true);
  const auto [plain, bad_plain] = run(false);
  std::size_t multi_face = 0, large_ring = 0;
  for (const auto& [kind, n] : attacked.by_kind) {
    if (kind.starts_with("multi-face-")) multi_face += n;
    if (kind.starts_with("edge-") && std::stoi(kind.substr(5)) > 7) large_ring += n;
  }
  EXPECT_GT(multi_face, 0u);
  EXPECT_GT(large_ring, 0u);
  for (const auto& [kind, n] : plain.by_kind) EXPECT_FALSE(kind.starts_with("multi-face-")) << kind;
  EXPECT_LT(bad_attacked, bad_plain);
}

TEST(Swap3D, RegionsInterfacesAndBoundaryStay) {
  const io::MeshData start = two_region_cube(600, 5);
  ASSERT_TRUE(db::from_mesh_data(start).is_valid()) << db::from_mesh_data(start).problems().front();
  MeshDb db = db::from_mesh_data(start);
  EXPECT_GT(swap_all(db, Criterion::delaunay).swaps, 0u);
  EXPECT_GT(swap_all(db, Criterion::max_min_sine).swaps, 0u);
  ASSERT_TRUE(db.is_valid()) << db.problems().front();
  const io::MeshData end = db::to_mesh_data(db);
  EXPECT_EQ(end.vertex_count(), start.vertex_count());
  expect_same_volumes(region_volumes(start), region_volumes(end));
  // The interface is untouched face for face; the cube's faces keep their area (2-2 swaps
  // may reconnect a model face, never move it).
  auto interface = [](const io::MeshData& d) {
    io::MeshData only = d;
    only.facets.clear();
    only.facet_class.clear();
    for (std::size_t f = 0; f < d.facet_count(); ++f) {
      if (d.facet_class[f] == io::ModelRef{2, 7}) {
        only.facets.insert(only.facets.end(), &d.facets[3 * f], &d.facets[3 * f] + 3);
        only.facet_class.push_back(d.facet_class[f]);
      }
    }
    return facet_set(only);
  };
  EXPECT_EQ(interface(end), interface(start));
  expect_same_volumes(face_areas(start), face_areas(end));
}

TEST(Swap3D, SameInputSameOutput) {
  const io::MeshData start = gen::random_cube(400, 8);
  MeshDb a = db::from_mesh_data(start), b = db::from_mesh_data(start);
  swap_all(a, Criterion::delaunay);
  swap_all(b, Criterion::delaunay);
  swap_all(a, Criterion::max_min_sine);
  swap_all(b, Criterion::max_min_sine);
  EXPECT_EQ(db::to_mesh_data(a).cells, db::to_mesh_data(b).cells);
}

TEST(Swap3D, FixedBoundaryIsNeverReconnected) {
  const io::MeshData start = gen::random_cube(300, 4);
  MeshDb db = db::from_mesh_data(start);
  const auto r = swap_all(db, Criterion::delaunay, /*boundary_mutable=*/false);
  EXPECT_EQ(r.by_kind.count("2-2"), 0u);
  EXPECT_EQ(facet_set(db::to_mesh_data(db)), facet_set(start));
}

std::optional<std::filesystem::path> shared_mesh(const char* name) {
  const char* data = std::getenv("MESHSWAP_SHARED_DATA");
  if (!data || !std::filesystem::exists(std::filesystem::path(data) / name)) return std::nullopt;
  return std::filesystem::path(data) / name;
}

TEST(Swap3D, Rand1ReachesTheReferenceQuality) {
  const auto file = shared_mesh("rand1.vtk");
  if (!file) GTEST_SKIP() << "rand1.vtk not found beside the project (../shared/data)";
  const io::MeshData start = io::read_mesh(*file);
  MeshDb db = db::from_mesh_data(start);
  const auto delaunay = swap_all(db, Criterion::delaunay);
  const auto sine = swap_all(db, Criterion::max_min_sine);
  ASSERT_TRUE(db.is_valid()) << db.problems().front();
  const io::MeshData end = db::to_mesh_data(db);
  const quality::QualitySummary q = quality::summarize_quality(3, end.xyz, end.cells);
  // The reference tool's output (../shared/data/README.md): 101, 98, 0.552.
  EXPECT_LE(q.cells_min_below_10(), 101u);
  EXPECT_LE(q.cells_max_above_160(), 98u);
  EXPECT_GE(q.mean_min_sine, 0.552);
  EXPECT_EQ(end.vertex_count(), start.vertex_count());
  expect_same_volumes(region_volumes(start), region_volumes(end));
  expect_same_volumes(face_areas(start), face_areas(end));
  // The reference tool's 10,931 swaps, counted as face flips, within 5%.
  EXPECT_NEAR(static_cast<double>(delaunay.flips + sine.flips), 10931.0, 0.05 * 10931.0);
}

TEST(Swap3D, Rand2ReachesTheReferenceQuality) {
  const auto file = shared_mesh("rand2.vtk");
  if (!file) GTEST_SKIP() << "rand2.vtk not found beside the project (../shared/data)";
  const io::MeshData start = io::read_mesh(*file);
  MeshDb db = db::from_mesh_data(start);
  const auto delaunay = swap_all(db, Criterion::delaunay);
  const auto sine = swap_all(db, Criterion::max_min_sine);
  ASSERT_TRUE(db.is_valid()) << db.problems().front();
  EXPECT_NEAR(static_cast<double>(delaunay.flips + sine.flips), 67441.0, 0.05 * 67441.0);
  const io::MeshData end = db::to_mesh_data(db);
  EXPECT_EQ(end.vertex_count(), start.vertex_count());
  expect_same_volumes(region_volumes(start), region_volumes(end));
  expect_same_volumes(face_areas(start), face_areas(end));
  const quality::QualitySummary after = quality::summarize_quality(3, end.xyz, end.cells);
  // The reference tool's output (../shared/data/README.md): 381, 330, 0.556.
  EXPECT_LE(after.cells_min_below_10(), 381u);
  EXPECT_LE(after.cells_max_above_160(), 330u);
  EXPECT_GE(after.mean_min_sine, 0.556);
}

}  // namespace
}  // namespace meshswap::testing
