// The IDL's interfaces over CGAL (server/cgal/cgal_idl.hpp): a mesh swapped through them,
// 2D or 3D, by bypass and glue in both call patterns, gives the cells a native swap in ours
// gives; the
// handles never name another entity once theirs is gone; the cavity calls refuse a cavity
// that would break the mesh and leave it as it was; the calls this database does not offer
// say so (notSupported), and so do bad handles and files.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "cells_and_facets.hpp"
#include "cgal/cgal_idl.hpp"
#include "cgal_run.hpp"
#include "db/convert.hpp"
#include "degrade.hpp"
#include "gen/shapes.hpp"
#include "io/mesh_io.hpp"
#include "mesh_invariants.hpp"
#include "random_meshes.hpp"
#include "runtime/api_error.hpp"
#include "swap_run.hpp"

namespace meshswap::testing {
namespace {

using glue::ErrorCode;
using idl::EntityTopology;
using idl::EntityType;
using swap::Criterion;
using Id = std::uint64_t;

cli::SwapPlan plan_of(std::vector<Criterion> criteria, bool blocks = false) {
  cli::SwapPlan plan;
  plan.criteria = std::move(criteria);
  plan.boundary_mutable = true;
  if (blocks) plan.faces_per_block = 64;
  return plan;
}

struct Way {
  cli::Linkage linkage;
  views::CallPattern pattern;
};
const std::vector<Way> kEveryWay{{cli::Linkage::bypass, views::CallPattern::block},
                                 {cli::Linkage::bypass, views::CallPattern::single},
                                 {cli::Linkage::glue, views::CallPattern::block},
                                 {cli::Linkage::glue, views::CallPattern::single}};
/// Each linkage and each call pattern once (the sanitized build's time).
const std::vector<Way> kTwoWays{{cli::Linkage::bypass, views::CallPattern::block},
                                {cli::Linkage::glue, views::CallPattern::single}};

/// Swapped natively in ours, and through CGAL's interfaces each of `ways`: the same cells,
/// swaps and invariants.
void expect_same_cells_through_cgal(const io::MeshData& start, const cli::SwapPlan& plan, const std::string& what,
                                    const std::vector<Way>& ways = kEveryWay) {
  db::MeshDb ours = db::from_mesh_data(start);
  const cli::SwapRun ours_run = cli::run_swaps(ours, plan);
  EXPECT_GT(ours_run.swaps(), 0u) << what << ": the test needs a mesh with swaps to make";
  const auto expected = as_sets(db::to_mesh_data(ours));
  for (const auto& [linkage, pattern] : ways) {
    const std::string way = what + ", " + cli::linkage_name(linkage) + " " + cli::call_pattern_name(pattern);
    const cli::CgalSwap in_cgal = cli::swap_in_cgal_through(start, what, linkage, {pattern, false}, plan);
    EXPECT_EQ(in_cgal.run.swaps(), ours_run.swaps()) << way;
    EXPECT_TRUE(as_sets(in_cgal.swapped) == expected) << way << ": other cells through CGAL's interfaces";
    EXPECT_EQ(swap_broke(invariants_of(start), invariants_of(in_cgal.swapped), start.dim == 2 || !plan.boundary_mutable),
              std::vector<std::string>{})
        << way;
  }
}

TEST(CgalIdl, RandomMeshesSwapToTheSameCellsAsInOurs) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (int regions : {1, 2}) {
      const io::MeshData start = random_cube_mesh(seed, regions);
      const std::string name = "seed " + std::to_string(seed) + ", " + describe(start);
      for (Criterion c : {Criterion::delaunay, Criterion::max_min_sine, Criterion::min_max_angle})
        expect_same_cells_through_cgal(start, plan_of({c}), name + ", " + swap::criterion_name(c));
      expect_same_cells_through_cgal(start, plan_of({Criterion::delaunay, Criterion::max_min_sine}, true),
                                     name + ", delaunay,max-min-sine in blocks");
    }
  }
}

TEST(CgalIdl, RandomSquaresSwapToTheSameCellsAsInOurs) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (int regions : {1, 2}) {
      const io::MeshData start = random_square_mesh(seed, regions);
      const std::string name = "seed " + std::to_string(seed) + ", " + describe(start);
      for (Criterion c : {Criterion::delaunay, Criterion::max_min_sine, Criterion::min_max_angle})
        expect_same_cells_through_cgal(start, plan_of({c}), name + ", " + swap::criterion_name(c));
    }
  }
}

/// The paper's 2D meshes made poor as meshswap generate makes them, and a user's own measure
/// (the generator's worsening one) on the good ones.
TEST(CgalIdl, HoleAndCircleSwapToTheSameCellsAsInOurs) {
  for (const auto& [name, good] : {std::pair<std::string, io::MeshData>{"hole", gen::hole_mesh(1)},
                                   {"circle", gen::circle_mesh(1)}}) {
    db::MeshDb poor = db::from_mesh_data(good);
    cli::degrade_2d(poor);
    const io::MeshData start = db::to_mesh_data(poor);
    for (Criterion c : {Criterion::delaunay, Criterion::max_min_sine, Criterion::min_max_angle})
      expect_same_cells_through_cgal(start, plan_of({c}), name + ", " + swap::criterion_name(c), kTwoWays);
    expect_same_cells_through_cgal(start, plan_of({Criterion::delaunay, Criterion::max_min_sine}),
                                   name + ", delaunay,max-min-sine");
    const cli::WorseningMeasure worsening;
    cli::SwapPlan user = plan_of({Criterion::user});
    user.user = &worsening;
    expect_same_cells_through_cgal(good, user, name + ", a user's measure", kTwoWays);
  }
}

TEST(CgalIdl, Rand1SwapsToTheSameCellsAsInOurs) {
  const char* dir = std::getenv("MESHSWAP_SHARED_DATA");
  if (!dir || !std::filesystem::exists(std::filesystem::path(dir) / "rand1.vtk")) GTEST_SKIP() << "no shared data";
  const io::MeshData start = io::read_mesh(std::filesystem::path(dir) / "rand1.vtk");
  expect_same_cells_through_cgal(start, plan_of({Criterion::delaunay, Criterion::max_min_sine}),
                                 "rand1.vtk, delaunay,max-min-sine");
}

// ---- handles and refusals ---------------------------------------------------------------------

int code_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const glue::ApiError& e) {
    return e.code();
  }
  return 0;
}

std::vector<Id> all_of(idl::glue::MeshApi& mesh, EntityType type) {
  std::vector<Id> out;
  mesh.getEntities(mesh.getRootSet(), type, EntityTopology::ALL_TOPOLOGIES, out);
  return out;
}

TEST(CgalIdl, HandlesOfDeletedEntitiesAreStaleAndNeverGivenAgain) {
  for (const io::MeshData& start : {random_cube_mesh(2, 2), random_square_mesh(2, 2)}) {
    SCOPED_TRACE(describe(start));
    const cgal::CgalIdl idl = cgal::new_cgal_idl(start);
    idl::glue::MeshApi& mesh = *idl.mesh;
    const EntityType cell_type = start.dim == 3 ? EntityType::REGION : EntityType::FACE;
    const EntityType facet_type = start.dim == 3 ? EntityType::FACE : EntityType::EDGE;
    const std::vector<Id> cells_before = all_of(mesh, cell_type), facets_before = all_of(mesh, facet_type);
    std::vector<std::vector<Id>> vertices_before;  // of each entity of cells_before, then facets_before
    for (const auto* list : {&cells_before, &facets_before})
      for (const Id h : *list) mesh.getEntAdj(h, EntityType::VERTEX, vertices_before.emplace_back());
    const cli::SwapRun run =
        cli::run_through(idl, cli::Linkage::bypass,
                         {views::CallPattern::block, false}, plan_of({Criterion::delaunay, Criterion::max_min_sine}));
    ASSERT_GT(run.swaps(), 0u);
    const std::vector<Id> cells_after = all_of(mesh, cell_type), facets_after = all_of(mesh, facet_type);
    std::vector<Id> adjacent;
    std::size_t stale = 0, entity = 0;
    for (const auto& [before, after] : {std::pair{&cells_before, &cells_after}, std::pair{&facets_before, &facets_after}}) {
      for (const Id h : *before) {
        const std::vector<Id>& was_on = vertices_before[entity++];
        if (std::find(after->begin(), after->end(), h) != after->end()) {
          // A handle that lives on names the entity it named (CGAL reuses a deleted cell's
          // memory and its stamp: the handle must not follow them).
          mesh.getEntAdj(h, EntityType::VERTEX, adjacent);
          EXPECT_EQ(adjacent, was_on) << "handle " << h << " names another entity now";
          continue;
        }
        ++stale;
        EXPECT_EQ(code_of([&] { mesh.getEntAdj(h, EntityType::VERTEX, adjacent); }),
                  static_cast<int>(ErrorCode::invalid_entity_handle));
        EXPECT_FALSE(mesh.isEntContained(mesh.getRootSet(), h));
      }
    }
    EXPECT_GT(stale, 0u) << "the swap deleted cells and facets";
    EXPECT_EQ(cgal::validity_fault(idl), "");
    for (const Id bad : {Id{0}, Id{12345}, (Id{3} << 56) | 999999999}) {
      EXPECT_EQ(code_of([&] { mesh.getEntAdj(bad, EntityType::VERTEX, adjacent); }),
                static_cast<int>(ErrorCode::invalid_entity_handle));
    }
  }
}

/// replaceCavities of one cavity: the old cells, the new cells' vertices; the error's code
/// and message (code 0 when accepted).
std::pair<int, std::string> replace_one(idl::glue::MeshApi& mesh, const std::vector<Id>& old_cells,
                                        const std::vector<Id>& new_vertices, int per) {
  std::vector<Id> cells, facets;
  try {
    mesh.replaceCavities(mesh.getRootSet(), 0, old_cells, std::vector<std::uint32_t>(old_cells.size(), 0),
                         std::vector<std::int32_t>{0, static_cast<std::int32_t>(old_cells.size())}, new_vertices,
                         std::vector<std::int32_t>{0, static_cast<std::int32_t>(new_vertices.size()) / per},
                         std::vector<Id>{0}, cells, facets);
  } catch (const glue::ApiError& e) {
    return {e.code(), e.what()};
  }
  return {0, ""};
}

TEST(CgalIdl, A2DCavityMustBeAnEdgeFlipThatKeepsTheMeshValid) {
  const cgal::CgalIdl idl = cgal::new_cgal_idl(random_square_mesh(1, 1));
  idl::glue::MeshApi& mesh = *idl.mesh;
  const auto before = as_sets(cgal::to_mesh_data(idl));
  // Two faces on a free edge (an edge with two faces: the mesh's inner edges are free).
  std::vector<Id> sides, a, b;
  for (const Id e : all_of(mesh, EntityType::EDGE)) {
    mesh.getEntAdj(e, EntityType::FACE, sides);
    if (sides.size() == 2) break;
  }
  ASSERT_EQ(sides.size(), 2u);
  mesh.getEntAdj(sides[0], EntityType::VERTEX, a);
  mesh.getEntAdj(sides[1], EntityType::VERTEX, b);
  const auto refused = [&](const std::vector<Id>& olds, const std::vector<Id>& news, const char* why) {
    const auto [code, message] = replace_one(mesh, olds, news, 3);
    EXPECT_EQ(code, static_cast<int>(ErrorCode::entity_creation_error)) << why;
    EXPECT_NE(message.find(why), std::string::npos) << message;
  };
  refused({sides[0]}, {a[0], a[1], a[2]}, "two faces for two");
  refused(sides, {a[1], a[0], a[2], b[1], b[0], b[2]}, "not counter-clockwise");
  refused(sides, {a[0], a[1], a[2], b[0], b[1], b[2]}, "already an edge of the mesh");
  EXPECT_TRUE(as_sets(cgal::to_mesh_data(idl)) == before);
  EXPECT_EQ(cgal::validity_fault(idl), "");
}

TEST(CgalIdl, ACavityThatWouldBreakTheMeshIsRefusedAndChangesNothing) {
  const cgal::CgalIdl idl = cgal::new_cgal_idl(random_cube_mesh(1, 1));
  idl::glue::MeshApi& mesh = *idl.mesh;
  const auto before = as_sets(cgal::to_mesh_data(idl));
  const Id cell = all_of(mesh, EntityType::REGION).front();
  std::vector<Id> v, cells, facets;
  mesh.getEntAdj(cell, EntityType::VERTEX, v);
  const std::vector<Id> inverted{v[1], v[0], v[2], v[3]}, twice{v[0], v[0], v[2], v[3]};
  const std::vector<std::int32_t> one{0, 1};
  for (const auto& [new_cells, why] : {std::pair{inverted, "not positively oriented"}, std::pair{twice, "one vertex twice"}}) {
    try {
      mesh.replaceCavities(mesh.getRootSet(), 0, std::vector<Id>{cell}, std::vector<std::uint32_t>{0}, one, new_cells,
                           one, std::vector<Id>{0}, cells, facets);
      ADD_FAILURE() << "accepted a cavity whose new cell is " << why;
    } catch (const glue::ApiError& e) {
      EXPECT_EQ(e.code(), static_cast<int>(ErrorCode::entity_creation_error));
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("replaceCavities (cavity 0)"), std::string::npos) << e.what();
    }
  }
  // The cell by itself again: the same space, but every facet already in the mesh.
  EXPECT_EQ(code_of([&] {
              mesh.replaceCavities(mesh.getRootSet(), 0, std::vector<Id>{cell}, std::vector<std::uint32_t>{2}, one, v,
                                   one, std::vector<Id>{0}, cells, facets);
            }),
            static_cast<int>(ErrorCode::invalid_entity_handle));  // oldMade 2: no such new cell
  EXPECT_TRUE(as_sets(cgal::to_mesh_data(idl)) == before);
  EXPECT_EQ(cgal::validity_fault(idl), "");
}

TEST(CgalIdl, TheCallsItDoesNotOfferSaySo) {
  const cgal::CgalIdl idl = cgal::new_cgal_idl(random_cube_mesh(1, 1));
  idl::glue::MeshApi& mesh = *idl.mesh;
  const Id cell = all_of(mesh, EntityType::REGION).front();
  Id made = 0;
  idl::CreationStatus status{};
  const auto not_supported = static_cast<int>(ErrorCode::not_supported);
  EXPECT_EQ(code_of([&] { mesh.deleteEnt(cell); }), not_supported);
  EXPECT_EQ(code_of([&] { mesh.createEnt(EntityTopology::TETRAHEDRON, std::vector<Id>{1, 2, 3, 4}, made, status); }),
            not_supported);
  EXPECT_EQ(code_of([&] { mesh.createEntSet(false); }), not_supported);
  EXPECT_EQ(code_of([&] { mesh.createTag("t", 1, idl::TagValueType::INTEGER); }), not_supported);
  EXPECT_EQ(code_of([&] { idl.relations->setEntClassification(cell, 1); }), not_supported);
  std::vector<Id> listed;
  EXPECT_EQ(code_of([&] { mesh.getEntities(12345, EntityType::REGION, EntityTopology::ALL_TOPOLOGIES, listed); }),
            static_cast<int>(ErrorCode::invalid_entityset_handle));
  // The cell is still there: nothing above changed the mesh.
  std::vector<Id> v;
  mesh.getEntAdj(cell, EntityType::VERTEX, v);
  EXPECT_EQ(v.size(), 4u);
}

/// A fresh directory for one test, removed with the object.
struct ScratchDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("meshswap-cgal-idl-" + std::to_string(::getpid()));
  ScratchDir() { std::filesystem::create_directories(path); }
  ~ScratchDir() { std::filesystem::remove_all(path); }
  std::filesystem::path operator/(const std::string& name) const { return path / name; }
};

TEST(CgalIdl, LoadRefusesWhatItCannotHoldNamingTheFile) {
  ScratchDir dir;
  const auto square = dir / "square.msh", cube = dir / "cube.msh";
  io::write_mesh(random_square_mesh(1, 1), square.string());
  io::write_mesh(random_cube_mesh(1, 1), cube.string());
  const cgal::CgalIdl idl = cgal::new_cgal_idl(3);
  idl::glue::MeshApi& mesh = *idl.mesh;
  const Id root = mesh.getRootSet();
  std::vector<Id> cells;
  EXPECT_EQ(code_of([&] { cells = all_of(mesh, EntityType::REGION); }), static_cast<int>(ErrorCode::failure));
  EXPECT_EQ(code_of([&] { mesh.load(root, (dir / "missing.msh").string(), ""); }), static_cast<int>(ErrorCode::file_not_found));
  try {
    mesh.load(root, square.string(), "");
    ADD_FAILURE() << "a 2D mesh loaded";
  } catch (const glue::ApiError& e) {
    EXPECT_EQ(e.code(), static_cast<int>(ErrorCode::not_supported));
    EXPECT_NE(std::string(e.what()).find(square.string()), std::string::npos) << e.what();
  }
  mesh.load(root, cube.string(), "");
  EXPECT_EQ(mesh.getNumOfType(root, EntityType::REGION), static_cast<std::int32_t>(random_cube_mesh(1, 1).cell_count()));
  EXPECT_EQ(code_of([&] { mesh.load(root, cube.string(), ""); }), static_cast<int>(ErrorCode::mesh_already_loaded));
  mesh.save(root, (dir / "out.msh").string(), "");
  EXPECT_TRUE(as_sets(io::read_mesh(dir / "out.msh")) == as_sets(io::read_mesh(cube)));
}

}  // namespace
}  // namespace meshswap::testing
