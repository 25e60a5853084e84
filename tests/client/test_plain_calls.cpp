// A database that offers only the plain iMesh calls: Mesh.replaceCavities and the cavity
// streams, optional in idl/mesh.capnp, answer notSupported. The paper's call pattern finds
// that out and swaps through createEnt and deleteEnt to the same cells as the native swap;
// the block pattern, which needs them, stops with the error and leaves the mesh as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "api/db_mesh.hpp"
#include "api/db_model.hpp"
#include "db/convert.hpp"
#include "degrade.hpp"
#include "db/native_view_2d.hpp"
#include "db/native_view_3d.hpp"
#include "gen/random_cube.hpp"
#include "gen/shapes.hpp"
#include "runtime/api_error.hpp"
#include "swap2d/edge_swapper.hpp"
#include "swap3d/swapper3d.hpp"
#include "views/api_views.hpp"
#include "views/block_views.hpp"

namespace meshswap::views {
namespace {

using swap::Criterion;

/// Our database, less the optional calls.
class MeshWithoutCavityCalls : public idl::glue::MeshForwarding {
 public:
  using MeshForwarding::MeshForwarding;
  void replaceCavities(std::uint64_t, std::uint64_t, std::span<const std::uint64_t>, std::span<const std::uint32_t>,
                       std::span<const std::int32_t>, std::span<const std::uint64_t>, std::span<const std::int32_t>,
                       std::span<const std::uint64_t>, std::vector<std::uint64_t>&,
                       std::vector<std::uint64_t>&) override {
    refuse("replaceCavities");
  }
  std::uint64_t openCavityStream(std::uint64_t, std::uint64_t) override { refuse("openCavityStream"); }
  void streamCavities(std::uint64_t, std::span<const std::uint64_t>, std::span<const std::uint32_t>,
                      std::span<const std::int32_t>, std::span<const std::uint64_t>, std::span<const std::int32_t>,
                      std::span<const std::uint64_t>) override {
    refuse("streamCavities");
  }
  void collectCavities(std::uint64_t, std::vector<std::uint64_t>&, std::vector<std::uint64_t>&) override {
    refuse("collectCavities");
  }
  void closeCavityStream(std::uint64_t) override { refuse("closeCavityStream"); }

 private:
  [[noreturn]] static void refuse(const std::string& call) {
    throw glue::ApiError(glue::ErrorCode::not_supported, "Mesh." + call + ": not offered by this database");
  }
};

struct PlainDatabase {
  explicit PlainDatabase(const io::MeshData& start)
      : instance(std::make_shared<api::MeshInstance>(db::from_mesh_data(start))) {}
  std::shared_ptr<api::MeshInstance> instance;
  api::DbMesh full{instance};
  MeshWithoutCavityCalls mesh{full};
  api::DbModel model{instance};
  api::DbRelations relations{instance};
  ApiMesh api{mesh, model, relations};
};

/// Each cell as its sorted vertex slots with its region.
std::set<std::pair<std::vector<std::uint32_t>, io::ModelRef>> cells_of(const io::MeshData& d) {
  std::set<std::pair<std::vector<std::uint32_t>, io::ModelRef>> out;
  const std::size_t per = static_cast<std::size_t>(d.dim + 1);
  for (std::size_t c = 0; c < d.cell_count(); ++c) {
    std::vector<std::uint32_t> t(d.cells.begin() + static_cast<std::ptrdiff_t>(per * c),
                                 d.cells.begin() + static_cast<std::ptrdiff_t>(per * (c + 1)));
    std::sort(t.begin(), t.end());
    out.emplace(t, d.cell_class[c]);
  }
  return out;
}

swap::Swap3DSettings settings_3d(Criterion c) {
  swap::Swap3DSettings settings;
  settings.choice = {c, nullptr};
  settings.boundary_mutable = true;
  return settings;
}

TEST(PlainCalls, TheOneCallPatternSwapsA3DMeshWithoutTheOptionalCalls) {
  const io::MeshData start = gen::random_cube(200, 3);
  for (Criterion c : {Criterion::delaunay, Criterion::max_min_sine}) {
    db::MeshDb native_db = db::from_mesh_data(start);
    db::NativeView3D native(native_db, native_db.sets().root(), std::nullopt);
    ASSERT_GT(swap::Swapper3D<db::NativeView3D>(native, settings_3d(c)).swap_all().swaps, 0u);

    PlainDatabase plain(start);
    ApiView3D view(plain.api);
    swap::Swapper3D<ApiView3D> swapper(view, settings_3d(c));
    swapper.swap_all();
    db::MeshDb& db = plain.instance->db();
    ASSERT_TRUE(db.is_valid()) << db.problems().front();
    EXPECT_EQ(cells_of(db::to_mesh_data(db)), cells_of(db::to_mesh_data(native_db))) << swap::criterion_name(c);
  }
}

TEST(PlainCalls, TheOneCallPatternSwapsA2DMeshWithoutTheOptionalCalls) {
  const io::MeshData start = [] {
    db::MeshDb hole = db::from_mesh_data(gen::hole_mesh(5));
    cli::degrade_2d(hole);  // the paper's way: the swap then has work to do
    return db::to_mesh_data(hole);
  }();
  db::MeshDb native_db = db::from_mesh_data(start);
  db::NativeView2D native(native_db, native_db.sets().root(), std::nullopt);
  ASSERT_GT(swap::EdgeSwapper2D<db::NativeView2D>(native, {Criterion::delaunay, nullptr}, true).swap_all().swaps, 0u);

  PlainDatabase plain(start);
  ApiView2D view(plain.api);
  swap::EdgeSwapper2D<ApiView2D>(view, {Criterion::delaunay, nullptr}, true).swap_all();
  db::MeshDb& db = plain.instance->db();
  ASSERT_TRUE(db.is_valid()) << db.problems().front();
  EXPECT_EQ(cells_of(db::to_mesh_data(db)), cells_of(db::to_mesh_data(native_db)));
}

TEST(PlainCalls, TheBlockPatternStopsWithTheErrorAndChangesNothing) {
  const io::MeshData start = gen::random_cube(200, 3);
  PlainDatabase plain(start);
  try {
    BlockView3D view(plain.api);
    swap::Swapper3D<BlockView3D> swapper(view, settings_3d(Criterion::delaunay));
    swapper.swap_all();
    view.finish();
    FAIL() << "the block pattern swapped without the cavity calls";
  } catch (const glue::ApiError& e) {
    EXPECT_EQ(e.code(), static_cast<int>(glue::ErrorCode::not_supported));
    EXPECT_NE(std::string(e.what()).find("not offered by this database"), std::string::npos) << e.what();
  }
  EXPECT_EQ(cells_of(db::to_mesh_data(plain.instance->db())), cells_of(start));
}

}  // namespace
}  // namespace meshswap::views
