#pragma once
// MeshService: the Service interface (idl/service.capnp) — a server's front door. Every mesh
// it makes is the caller's own: it lives as long as the caller holds one of its interfaces
// (over RPC: until the client lets go or its connection dies).
#include <functional>
#include <memory>

#include "api/mesh_instance.hpp"
#include "api/mesh_interfaces.hpp"
#include "service.glue.hpp"

namespace meshswap::service {

using idl::glue::MeshApi;
using idl::glue::ModelApi;
using idl::glue::RelationsApi;

/// Makes the three interfaces of a new, empty mesh of dimension dim on another database.
using NewMesh = std::function<api::MeshInterfaces(std::int32_t dim)>;

class MeshService final : public idl::glue::ServiceApi {
 public:
  /// shared: the mesh offered by sharedMesh() (null: none). new_mesh: the database newMesh
  /// makes meshes on (empty: meshswap's own).
  explicit MeshService(std::shared_ptr<api::MeshInstance> shared = nullptr, NewMesh new_mesh = {})
      : shared_(std::move(shared)), new_mesh_(std::move(new_mesh)) {}

  void newMesh(std::int32_t dim, std::shared_ptr<MeshApi>& mesh, std::shared_ptr<ModelApi>& model,
               std::shared_ptr<RelationsApi>& relations) override;
  std::shared_ptr<idl::glue::Swap2DApi> newSwap2D() override;
  std::shared_ptr<idl::glue::Swap3DApi> newSwap3D() override;
  void sharedMesh(std::shared_ptr<MeshApi>& mesh, std::shared_ptr<ModelApi>& model,
                  std::shared_ptr<RelationsApi>& relations) override;

 private:
  std::shared_ptr<api::MeshInstance> shared_;
  NewMesh new_mesh_;
};

/// The three interfaces of one mesh instance.
void interfaces_of(const std::shared_ptr<api::MeshInstance>& instance, std::shared_ptr<MeshApi>& mesh,
                   std::shared_ptr<ModelApi>& model, std::shared_ptr<RelationsApi>& relations);

}  // namespace meshswap::service
