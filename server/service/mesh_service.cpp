#include "service/mesh_service.hpp"

#include "api/db_mesh.hpp"
#include "api/db_model.hpp"
#include "db/error.hpp"
#include "service/swap_service.hpp"

namespace meshswap::service {

void interfaces_of(const std::shared_ptr<api::MeshInstance>& instance, std::shared_ptr<MeshApi>& mesh,
                   std::shared_ptr<ModelApi>& model, std::shared_ptr<RelationsApi>& relations) {
  mesh = std::make_shared<api::DbMesh>(instance);
  model = std::make_shared<api::DbModel>(instance);
  relations = std::make_shared<api::DbRelations>(instance);
}

void MeshService::newMesh(std::int32_t dim, std::shared_ptr<MeshApi>& mesh, std::shared_ptr<ModelApi>& model,
                          std::shared_ptr<RelationsApi>& relations) {
  if (dim != 2 && dim != 3) throw db::DbError(db::ErrorCode::invalid_argument, "newMesh", "dimension must be 2 or 3");
  if (new_mesh_) {
    api::MeshInterfaces made = new_mesh_(dim);
    mesh = std::move(made.mesh);
    model = std::move(made.model);
    relations = std::move(made.relations);
    return;
  }
  auto instance = std::make_shared<api::MeshInstance>(dim);
  instance->batches_on_callers_thread();  // the server's loop runs beside its client already
  interfaces_of(instance, mesh, model, relations);
}

std::shared_ptr<idl::glue::Swap2DApi> MeshService::newSwap2D() { return std::make_shared<ServerSwap2D>(); }

std::shared_ptr<idl::glue::Swap3DApi> MeshService::newSwap3D() { return std::make_shared<ServerSwap3D>(); }

void MeshService::sharedMesh(std::shared_ptr<MeshApi>& mesh, std::shared_ptr<ModelApi>& model,
                             std::shared_ptr<RelationsApi>& relations) {
  if (!shared_) {
    throw db::DbError(db::ErrorCode::not_supported, "sharedMesh", "this server was started without --mesh");
  }
  interfaces_of(shared_, mesh, model, relations);
}

}  // namespace meshswap::service
