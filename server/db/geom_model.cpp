#include "db/geom_model.hpp"

#include <string>

#include "db/error.hpp"

namespace meshswap::db {

ModelIndex GeomModel::add(const io::ModelEntity& entity) {
  if (by_ref_.count(entity.ref)) {
    throw DbError(ErrorCode::invalid_argument, "GeomModel::add",
                  "model entity (" + std::to_string(entity.ref.dim) + ", " +
                      std::to_string(entity.ref.tag) + ") already exists");
  }
  for (int tag : entity.boundary_tags) at({entity.ref.dim - 1, tag < 0 ? -tag : tag}, "GeomModel::add");
  const auto index = static_cast<ModelIndex>(entities_.size());
  entities_.push_back(entity);
  by_ref_.emplace(entity.ref, index);
  return index;
}

std::optional<ModelIndex> GeomModel::find(io::ModelRef ref) const {
  auto it = by_ref_.find(ref);
  if (it == by_ref_.end()) return std::nullopt;
  return it->second;
}

ModelIndex GeomModel::at(io::ModelRef ref, const char* call) const {
  if (auto i = find(ref)) return *i;
  throw DbError(ErrorCode::invalid_argument, call,
                "no model entity (" + std::to_string(ref.dim) + ", " + std::to_string(ref.tag) + ")");
}

std::vector<ModelIndex> GeomModel::boundary(ModelIndex i) const {
  std::vector<ModelIndex> out;
  const io::ModelEntity& e = entity(i);
  for (int tag : e.boundary_tags) {
    if (const auto b = find({e.ref.dim - 1, tag < 0 ? -tag : tag})) out.push_back(*b);  // a tag the model lacks names nothing
  }
  return out;
}

std::vector<ModelIndex> GeomModel::bounded_by(ModelIndex i) const {
  std::vector<ModelIndex> out;
  const io::ModelRef ref = entity(i).ref;
  for (std::size_t j = 0; j < entities_.size(); ++j) {
    const io::ModelEntity& e = entities_[j];
    if (e.ref.dim != ref.dim + 1) continue;
    for (int tag : e.boundary_tags) {
      if ((tag < 0 ? -tag : tag) == ref.tag) out.push_back(static_cast<ModelIndex>(j));
    }
  }
  return out;
}

}  // namespace meshswap::db
