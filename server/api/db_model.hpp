#pragma once
// DbModel and DbRelations: the Model (idl/geom.capnp) and Relations (idl/rel.capnp)
// interfaces on the database's geometric model and classification (GeomModelApi: the Model
// interface on any database's GeomModel). A model entity's handle
// is its ModelIndex + 1, so that 0 stays "none".
#include <functional>
#include <memory>

#include "api/mesh_instance.hpp"
#include "geom.glue.hpp"
#include "rel.glue.hpp"

namespace meshswap::api {

std::uint64_t model_handle(db::ModelIndex index);
/// kUnclassified for 0; otherwise the index, which must name a model entity (a DbError
/// naming call otherwise).
db::ModelIndex model_index(const db::GeomModel& model, std::uint64_t handle, const char* call);

/// The Model interface on a geometric model, whichever database holds it: `model` gives it
/// at each call (a load may replace it).
class GeomModelApi : public idl::glue::ModelApi {
 public:
  explicit GeomModelApi(std::function<const db::GeomModel&()> model) : model_(std::move(model)) {}

  std::int32_t getNumOfType(std::int32_t dim) override;
  void getEntities(std::int32_t dim, std::vector<std::uint64_t>& entities) override;
  std::int32_t getEntType(std::uint64_t entity) override;
  void getEntArrType(std::span<const std::uint64_t> entities, std::vector<std::int32_t>& dims) override;
  std::int32_t getEntId(std::uint64_t entity) override;
  void getEntAdj(std::uint64_t entity, std::int32_t dimRequested, std::vector<std::uint64_t>& adjacent) override;

 private:
  const db::GeomModel& model() const { return model_(); }
  db::ModelIndex index_of(std::uint64_t entity, const char* call) const;

  std::function<const db::GeomModel&()> model_;
};

/// The Model interface on meshswap's database.
class DbModel final : public GeomModelApi {
 public:
  explicit DbModel(std::shared_ptr<MeshInstance> instance)
      : GeomModelApi([instance = std::move(instance)]() -> const db::GeomModel& { return instance->db().model(); }) {}
};

class DbRelations final : public idl::glue::RelationsApi {
 public:
  explicit DbRelations(std::shared_ptr<MeshInstance> instance) : instance_(std::move(instance)) {}

  std::uint64_t getEntClassification(std::uint64_t entity) override;
  void getEntArrClassification(std::span<const std::uint64_t> entities, std::vector<std::uint64_t>& modelEntities) override;
  void setEntClassification(std::uint64_t entity, std::uint64_t modelEntity) override;
  void setEntArrClassification(std::span<const std::uint64_t> entities,
                               std::span<const std::uint64_t> modelEntities) override;
  void rmvEntClassification(std::uint64_t entity) override;

 private:
  db::MeshDb& db() { return instance_->db(); }

  std::shared_ptr<MeshInstance> instance_;
};

}  // namespace meshswap::api
