// CGAL as a second mesh database (server/cgal/: a C3T3 in 3D, a constrained triangulation in
// 2D): the same input mesh swapped in CGAL through the view straight over it gives the same
// output cells as in ours — the same cells
// as vertex sets with their regions, the same boundary and interface facets with their model
// faces — under every criterion, the list delaunay,max-min-sine, whole and in blocks, with
// the boundary mutable; CGAL's own validity holds after each swap, the property tests'
// invariants hold on CGAL's output, and CGAL reused the memory of the cells the swap deleted.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cgal/cgal_mesh_3.hpp"
#include "cgal/cgal_view_3d.hpp"
#include "cgal_run.hpp"
#include "cells_and_facets.hpp"
#include "db/convert.hpp"
#include "degrade.hpp"
#include "gen/shapes.hpp"
#include "io/mesh_io.hpp"
#include "mesh_invariants.hpp"
#include "random_meshes.hpp"
#include "swap3d/swapper3d.hpp"
#include "swap_run.hpp"

namespace meshswap::testing {
namespace {

using swap::Criterion;

cli::SwapPlan plan_of(std::vector<Criterion> criteria, bool blocks, bool recursion = true) {
  cli::SwapPlan plan;
  plan.criteria = std::move(criteria);
  plan.boundary_mutable = true;
  plan.recursion = recursion;
  if (blocks) plan.faces_per_block = 64;
  return plan;
}

/// Swapped in ours and in CGAL: the same sets, and swaps made.
void expect_same_cells(const io::MeshData& start, const cli::SwapPlan& plan, const std::string& what) {
  db::MeshDb ours = db::from_mesh_data(start);
  const cli::SwapRun ours_run = cli::run_swaps(ours, plan);
  const cli::CgalSwap in_cgal = cli::swap_in_cgal(start, what, plan);  // throws if CGAL finds it invalid
  EXPECT_GT(ours_run.swaps(), 0u) << what << ": the test needs a mesh with swaps to make";
  EXPECT_EQ(in_cgal.run.swaps(), ours_run.swaps()) << what;
  EXPECT_TRUE(as_sets(in_cgal.swapped) == as_sets(db::to_mesh_data(ours))) << what << ": other cells in CGAL";
  // And, measured without either database: what a swap must keep (vertices, volumes, each
  // region's volume, the boundary's model faces and the interfaces), CGAL's output kept.
  const bool fixed_boundary = start.dim == 2 || !plan.boundary_mutable;
  EXPECT_EQ(swap_broke(invariants_of(start), invariants_of(in_cgal.swapped), fixed_boundary), std::vector<std::string>{})
      << what;
}

constexpr Criterion kCriteria[] = {Criterion::delaunay, Criterion::max_min_sine, Criterion::min_max_angle};

TEST(CgalDatabase, RandomMeshesSwapToTheSameCellsAsInOurs) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (int regions : {1, 2}) {
      const io::MeshData start = random_cube_mesh(seed, regions);
      const std::string name = "seed " + std::to_string(seed) + ", " + describe(start);
      for (Criterion c : kCriteria) {
        for (bool blocks : {false, true}) {
          expect_same_cells(start, plan_of({c}, blocks),
                            name + ", " + swap::criterion_name(c) + (blocks ? ", in blocks" : ""));
        }
        expect_same_cells(start, plan_of({c}, false, false), name + ", " + swap::criterion_name(c) + ", no recursion");
      }
      expect_same_cells(start, plan_of({Criterion::delaunay, Criterion::max_min_sine}, false),
                        name + ", delaunay,max-min-sine");
    }
  }
}

/// The paper's Rand1 and Rand2, when the shared data is beside the project.
TEST(CgalDatabase, Rand1AndRand2SwapToTheSameCellsAsInOurs) {
  const char* dir = std::getenv("MESHSWAP_SHARED_DATA");
  if (!dir || !std::filesystem::exists(std::filesystem::path(dir) / "rand1.vtk")) GTEST_SKIP() << "no shared data";
  for (const char* name : {"rand1.vtk", "rand2.vtk"}) {
    const io::MeshData start = io::read_mesh(std::filesystem::path(dir) / name);
    for (Criterion c : kCriteria) {
      expect_same_cells(start, plan_of({c}, false), std::string(name) + ", " + swap::criterion_name(c));
      // A sweep without recursion may delete a listed face and make it again (Rand1 does).
      if (std::string(name) == "rand1.vtk") {
        expect_same_cells(start, plan_of({c}, false, false), std::string(name) + ", " + swap::criterion_name(c) + ", no recursion");
      }
    }
    expect_same_cells(start, plan_of({Criterion::delaunay, Criterion::max_min_sine}, false),
                      std::string(name) + ", delaunay,max-min-sine");
  }
}

TEST(CgalDatabase, RandomSquaresSwapToTheSameCellsAsInOurs) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (int regions : {1, 2}) {
      const io::MeshData start = random_square_mesh(seed, regions);
      const std::string name = "seed " + std::to_string(seed) + ", " + describe(start);
      for (Criterion c : kCriteria) {
        for (bool recursion : {true, false}) {
          expect_same_cells(start, plan_of({c}, false, recursion),
                            name + ", " + swap::criterion_name(c) + (recursion ? "" : ", no recursion"));
        }
      }
    }
  }
}

/// A good 2D mesh made poor as meshswap generate makes it (client/degrade.hpp).
io::MeshData degraded(const io::MeshData& good) {
  db::MeshDb db = db::from_mesh_data(good);
  cli::degrade_2d(db);
  return db::to_mesh_data(db);
}

/// The paper's 2D meshes, as meshswap generate makes them; and a user's own measure (the
/// worsening one the generator uses) on the good ones.
TEST(CgalDatabase, HoleAndCircleSwapToTheSameCellsAsInOurs) {
  for (const auto& [name, good] : {std::pair<std::string, io::MeshData>{"hole", gen::hole_mesh(1)},
                                   {"circle", gen::circle_mesh(1)}}) {
    const cli::WorseningMeasure worsening;
    cli::SwapPlan user = plan_of({Criterion::user}, false);
    user.user = &worsening;
    expect_same_cells(good, user, name + ", a user's measure");
    const io::MeshData start = degraded(good);
    for (Criterion c : kCriteria) expect_same_cells(start, plan_of({c}, false, false), name + ", " + swap::criterion_name(c) + ", no recursion");
    for (Criterion c : kCriteria) expect_same_cells(start, plan_of({c}, false), name + ", " + swap::criterion_name(c));
    expect_same_cells(start, plan_of({Criterion::delaunay, Criterion::max_min_sine}, false), name + ", delaunay,max-min-sine");
  }
}

/// A small mesh of one region (2D: (2, 1); 3D: (3, 1)) on these points and cells, nothing
/// classified on the boundary: for meshes CGAL must refuse.
io::MeshData one_region(int dim, std::vector<double> xyz, std::vector<std::uint32_t> cells) {
  io::MeshData m;
  m.dim = dim;
  m.xyz.assign(xyz.begin(), xyz.end());
  m.cells = std::move(cells);
  m.vertex_class.assign(m.vertex_count(), {dim, 1});
  m.cell_class.assign(m.cell_count(), {dim, 1});
  m.model = {{{dim, 1}, "", {}}};
  return m;
}

/// What cgal::load says refusing `data`; empty (a failure) when it loads.
template <typename Mesh>
std::string refusal_of(const io::MeshData& data) {
  Mesh mesh;
  try {
    cgal::load(mesh, data);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "loaded";
  return {};
}

TEST(CgalDatabase, ATriangleOverlappingAnotherIsRefused) {
  // Two triangles of the unit square: the second crosses the first's diagonal (0 2).
  const io::MeshData bad = one_region(2, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, {0, 1, 2, 1, 3, 0});
  EXPECT_NE(refusal_of<cgal::CgalMesh2>(bad), "");
}

TEST(CgalDatabase, CgalReusesTheMemoryOfDeletedCells) {
  const io::MeshData start = random_cube_mesh(4, 1);
  cgal::CgalMesh3 mesh;
  cgal::load(mesh, start);
  const std::size_t cells_before = mesh.c3t3.triangulation().tds().cells().size();
  swap::Swap3DSettings settings;
  settings.choice = {Criterion::max_min_sine, nullptr};
  cgal::CgalView3D<cgal::Complex3> view(mesh.c3t3);
  swap::Swapper3D<cgal::CgalView3D<cgal::Complex3>> swapper(view, settings);
  const auto result = swapper.swap_all();
  ASSERT_GT(result.swaps, 10u);
  // Every swap makes at least two cells; without reuse the container would have grown by that.
  EXPECT_LT(mesh.c3t3.triangulation().tds().cells().capacity(), cells_before + 2 * result.swaps);
  EXPECT_EQ(cgal::validity_fault(mesh), "");
}

TEST(CgalDatabase, AFacetOnThreeCellsIsRefusedByCgalsLoader) {
  // Three tets on the facet (0, 1, 2), apexes above, below and beside.
  const io::MeshData fan = one_region(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1, 0.2, 0.2, -1, 0.3, 0.3, 0.5},
                                      {0, 1, 2, 3, 0, 2, 1, 4, 0, 1, 2, 5});
  const std::string why = refusal_of<cgal::CgalMesh3>(fan);
  EXPECT_NE(why.find("refuses"), std::string::npos) << why;
}

TEST(CgalDatabase, AMeshOfTwoPiecesIsRefusedSayingWhy) {
  // Two tets far apart: CGAL closes both boundaries around one infinite vertex.
  const io::MeshData two = one_region(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 0, 0, 6, 0, 0, 5, 1, 0, 5, 0, 1},
                                      {0, 1, 2, 3, 4, 5, 6, 7});
  const std::string why = refusal_of<cgal::CgalMesh3>(two);
  EXPECT_NE(why.find("one piece"), std::string::npos) << why;
}

TEST(CgalDatabase, AnInvertedCellIsNamedByTheValidityCheck) {
  cgal::CgalMesh3 mesh;
  cgal::load(mesh, random_cube_mesh(5, 1));
  ASSERT_EQ(cgal::validity_fault(mesh), "");
  const auto c = mesh.c3t3.cells_in_complex_begin();
  const auto v0 = c->vertex(0);
  c->set_vertex(0, c->vertex(1));
  c->set_vertex(1, v0);
  EXPECT_NE(cgal::validity_fault(mesh), "");
}

TEST(CgalDatabase, AMeshOfTheOtherDimensionIsRefused) {
  cgal::CgalMesh3 mesh3;
  EXPECT_THROW(cgal::load(mesh3, random_square_mesh(1, 1)), std::invalid_argument);
  cgal::CgalMesh2 mesh2;
  EXPECT_THROW(cgal::load(mesh2, random_cube_mesh(1, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace meshswap::testing
