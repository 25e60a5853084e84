#include "api/db_model.hpp"

#include <algorithm>
#include <string>

#include "db/error.hpp"

namespace meshswap::api {

using db::DbError;
using db::ErrorCode;
using db::ModelIndex;

std::uint64_t model_handle(ModelIndex index) {
  return index == db::kUnclassified ? 0 : static_cast<std::uint64_t>(index) + 1;
}

/// kUnclassified for 0; otherwise the index, which must name a model entity.
ModelIndex model_index(const db::GeomModel& model, std::uint64_t handle, const char* call) {
  if (handle == 0) return db::kUnclassified;
  const ModelIndex i = handle - 1 < model.size() ? static_cast<ModelIndex>(handle - 1) : db::kUnclassified;
  if (!model.valid(i)) {
    throw DbError(ErrorCode::invalid_entity_handle, call, "no model entity with handle " + std::to_string(handle));
  }
  return i;
}

namespace {

void check_dimension(std::int32_t dim, const char* call) {
  if (dim < 0 || dim > 3) throw DbError(ErrorCode::invalid_argument, call, "model dimension must be 0..3");
}

}  // namespace

ModelIndex GeomModelApi::index_of(std::uint64_t entity, const char* call) const {
  if (entity == 0) throw DbError(ErrorCode::invalid_entity_handle, call, "the null model entity");
  return model_index(model(), entity, call);
}

std::int32_t GeomModelApi::getNumOfType(std::int32_t dim) {
  check_dimension(dim, "getNumOfType");
  std::int32_t n = 0;
  for (const auto& e : model().entities()) n += e.ref.dim == dim ? 1 : 0;
  return n;
}

void GeomModelApi::getEntities(std::int32_t dim, std::vector<std::uint64_t>& entities) {
  check_dimension(dim, "getEntities");
  entities.clear();
  for (std::size_t i = 0; i < model().size(); ++i) {
    if (model().dim_of(static_cast<ModelIndex>(i)) == dim) entities.push_back(i + 1);
  }
}

std::int32_t GeomModelApi::getEntType(std::uint64_t entity) { return model().dim_of(index_of(entity, "getEntType")); }

void GeomModelApi::getEntArrType(std::span<const std::uint64_t> entities, std::vector<std::int32_t>& dims) {
  dims.resize(entities.size());
  for (std::size_t i = 0; i < entities.size(); ++i) dims[i] = model().dim_of(index_of(entities[i], "getEntArrType"));
}

std::int32_t GeomModelApi::getEntId(std::uint64_t entity) { return model().entity(index_of(entity, "getEntId")).ref.tag; }

void GeomModelApi::getEntAdj(std::uint64_t entity, std::int32_t dimRequested, std::vector<std::uint64_t>& adjacent) {
  const char* call = "getEntAdj";
  const ModelIndex i = index_of(entity, call);
  check_dimension(dimRequested, call);
  const int dim = model().dim_of(i);
  adjacent.clear();
  if (dimRequested == dim) return;
  // Walk down (boundary) or up (bounded_by) one dimension at a time, without repeats.
  std::vector<ModelIndex> level{i};
  for (int d = dim; d != dimRequested; d += dimRequested < dim ? -1 : 1) {
    std::vector<ModelIndex> next;
    for (ModelIndex m : level) {
      for (ModelIndex n : dimRequested < dim ? model().boundary(m) : model().bounded_by(m)) {
        if (std::find(next.begin(), next.end(), n) == next.end()) next.push_back(n);
      }
    }
    level = std::move(next);
  }
  for (ModelIndex m : level) adjacent.push_back(model_handle(m));
}

// ---- relations ----------------------------------------------------------------------------

std::uint64_t DbRelations::getEntClassification(std::uint64_t entity) {
  return model_handle(db().classification(db::Handle{entity}));
}

void DbRelations::getEntArrClassification(std::span<const std::uint64_t> entities,
                                          std::vector<std::uint64_t>& modelEntities) {
  modelEntities.resize(entities.size());
  for (std::size_t i = 0; i < entities.size(); ++i) {
    modelEntities[i] = model_handle(db().classification(db::Handle{entities[i]}));
  }
}

void DbRelations::setEntClassification(std::uint64_t entity, std::uint64_t modelEntity) {
  db().set_classification(db::Handle{entity}, model_index(db().model(), modelEntity, "setEntClassification"));
}

void DbRelations::setEntArrClassification(std::span<const std::uint64_t> entities,
                                          std::span<const std::uint64_t> modelEntities) {
  const char* call = "setEntArrClassification";
  if (entities.size() != modelEntities.size()) {
    throw DbError(ErrorCode::bad_array_size, call, "one model entity per mesh entity expected");
  }
  for (std::size_t i = 0; i < entities.size(); ++i) {
    db().set_classification(db::Handle{entities[i]}, model_index(db().model(), modelEntities[i], call));
  }
}

void DbRelations::rmvEntClassification(std::uint64_t entity) {
  db().set_classification(db::Handle{entity}, db::kUnclassified);
}

}  // namespace meshswap::api
