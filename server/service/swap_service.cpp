#include "service/swap_service.hpp"

#include <limits>

#include "db/error.hpp"
#include "db/native_view_2d.hpp"
#include "db/native_view_3d.hpp"
#include "service/api_qual_measure.hpp"
#include "swap2d/edge_swapper.hpp"
#include "swap3d/swapper3d.hpp"

namespace meshswap::service {

using db::DbError;
using db::ErrorCode;

namespace {

swap::Criterion criterion_of(SwapType type) {
  switch (type) {
    case SwapType::DELAUNAY: return swap::Criterion::delaunay;
    case SwapType::MAX_MIN_SINE: return swap::Criterion::max_min_sine;
    case SwapType::MIN_MAX_ANGLE: return swap::Criterion::min_max_angle;
    case SwapType::USER_DEFINED: return swap::Criterion::user;
  }
  throw DbError(ErrorCode::invalid_argument, "setSwapType", "not a swap type");
}

std::int32_t count(std::size_t swaps) {
  return static_cast<std::int32_t>(std::min<std::size_t>(swaps, std::numeric_limits<std::int32_t>::max()));
}

/// The swapAll scope, checked: a live set and, unless 0, a live integer tag.
std::optional<db::TagId> checked_scope(db::MeshDb& db, std::uint64_t set, std::uint64_t tag) {
  if (db::Handle{set}.kind() != db::EntityType::set || !db.sets().live(db::Handle{set})) {
    throw DbError(ErrorCode::invalid_entityset_handle, "swapAll", "not a live entity set of this mesh");
  }
  if (tag == 0) return std::nullopt;
  if (tag > std::numeric_limits<db::TagId>::max() ||
      db.tags().info(static_cast<db::TagId>(tag), "swapAll").type != db::TagType::integer) {
    throw DbError(ErrorCode::invalid_tag_handle, "swapAll", "the scope tag must be an integer tag");
  }
  return static_cast<db::TagId>(tag);
}

}  // namespace

template <typename Interface>
void SwapSettings<Interface>::setSwapType(SwapType type) {
  criterion_of(type);
  if (type == SwapType::USER_DEFINED && !user_) {
    throw DbError(ErrorCode::invalid_argument, "setSwapType", "userDefined needs setUserQualMeasure first");
  }
  type_ = type;
}

template <typename Interface>
void SwapSettings<Interface>::setUserQualMeasure(std::shared_ptr<idl::glue::QualMeasureApi> measure) {
  if (!measure) throw DbError(ErrorCode::invalid_argument, "setUserQualMeasure", "no measure");
  user_ = std::make_shared<ApiQualMeasure>(std::move(measure));
  type_ = SwapType::USER_DEFINED;
}

template <typename Interface>
void SwapSettings<Interface>::setMeshData(std::shared_ptr<idl::glue::MeshApi> mesh) {
  if (!dynamic_cast<api::DbMesh*>(mesh.get())) {
    throw DbError(ErrorCode::not_supported, "setMeshData",
                  "this Swap service runs in the server, on a mesh it holds: pass a Mesh made by the same "
                  "server (Service.newMesh or sharedMesh)");
  }
  mesh_ = std::move(mesh);
}

template <typename Interface>
db::MeshDb& SwapSettings<Interface>::mesh(const char* call, int dim) {
  if (!mesh_) throw DbError(ErrorCode::invalid_argument, call, "no mesh: call setMeshData first");
  db::MeshDb& db = static_cast<api::DbMesh&>(*mesh_).instance().db();
  if (db.dim() != dim) {
    throw DbError(ErrorCode::invalid_argument, call, "the mesh is " + std::to_string(db.dim()) + "D, the service " +
                                                         std::to_string(dim) + "D");
  }
  return db;
}

template <typename Interface>
swap::CriterionChoice SwapSettings<Interface>::choice() const {
  return {criterion_of(type_), user_.get()};
}

template class SwapSettings<idl::glue::Swap2DApi>;
template class SwapSettings<idl::glue::Swap3DApi>;

// ---- 2D -----------------------------------------------------------------------------------

std::int32_t ServerSwap2D::swap(std::uint64_t entity) {
  db::MeshDb& db = mesh("swap", 2);
  db.check(db::Handle{entity}, "swap");
  db::NativeView2D view(db, db.sets().root(), std::nullopt);
  swap::EdgeSwapper2D<db::NativeView2D> swapper(view, choice(), recursion_);
  return count(swapper.swap(db::Handle{entity}));
}

std::int32_t ServerSwap2D::swapAll(std::uint64_t set, std::uint64_t tag) {
  db::MeshDb& db = mesh("swapAll", 2);
  const auto scope = checked_scope(db, set, tag);
  db::NativeView2D view(db, db::Handle{set}, scope);
  swap::EdgeSwapper2D<db::NativeView2D> swapper(view, choice(), recursion_);
  return count(swapper.swap_all().swaps);
}

// ---- 3D -----------------------------------------------------------------------------------

namespace {

swap::Swap3DSettings settings_of(swap::CriterionChoice choice, bool recursion, bool edge_swapping,
                                 bool boundary_mutable) {
  swap::Swap3DSettings s;
  s.choice = choice;
  s.recursion = recursion;
  s.edge_swapping = edge_swapping;
  s.boundary_mutable = boundary_mutable;
  return s;
}

}  // namespace

std::int32_t ServerSwap3D::swap(std::uint64_t entity) {
  db::MeshDb& db = mesh("swap", 3);
  db.check(db::Handle{entity}, "swap");
  db::NativeView3D view(db, db.sets().root(), std::nullopt);
  swap::Swapper3D<db::NativeView3D> swapper(view, settings_of(choice(), recursion_, edge_swapping_, boundary_mutable_));
  return count(swapper.swap(db::Handle{entity}));
}

std::int32_t ServerSwap3D::swapAll(std::uint64_t set, std::uint64_t tag) {
  db::MeshDb& db = mesh("swapAll", 3);
  const auto scope = checked_scope(db, set, tag);
  db::NativeView3D view(db, db::Handle{set}, scope);
  swap::Swapper3D<db::NativeView3D> swapper(view, settings_of(choice(), recursion_, edge_swapping_, boundary_mutable_));
  return count(swapper.swap_all().swaps);
}

}  // namespace meshswap::service
