#pragma once
// GeomModel: the geometric model a mesh is classified on — model entities (dimension, tag,
// name), their boundary relations, and physical groups. Read with the mesh; mesh entities
// refer to model entities by ModelIndex (a position in entities()).
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::db {

using ModelIndex = std::int32_t;
inline constexpr ModelIndex kUnclassified = -1;

class GeomModel {
 public:
  /// Adds an entity; its boundary tags must name entities already added (of dimension dim-1).
  ModelIndex add(const io::ModelEntity& entity);
  /// The entity (dim, tag), if the model has it.
  std::optional<ModelIndex> find(io::ModelRef ref) const;
  /// Like find, but an absent entity is a DbError naming the call.
  ModelIndex at(io::ModelRef ref, const char* call) const;

  const io::ModelEntity& entity(ModelIndex i) const { return entities_[static_cast<std::size_t>(i)]; }
  int dim_of(ModelIndex i) const { return entity(i).ref.dim; }
  std::size_t size() const { return entities_.size(); }
  bool valid(ModelIndex i) const { return i >= 0 && static_cast<std::size_t>(i) < entities_.size(); }

  /// Model entities of dimension dim-1 bounding entity i.
  std::vector<ModelIndex> boundary(ModelIndex i) const;
  /// Model entities of dimension dim+1 that entity i bounds.
  std::vector<ModelIndex> bounded_by(ModelIndex i) const;

  std::vector<io::PhysicalGroup>& physicals() { return physicals_; }
  const std::vector<io::PhysicalGroup>& physicals() const { return physicals_; }
  const std::vector<io::ModelEntity>& entities() const { return entities_; }

 private:
  std::vector<io::ModelEntity> entities_;
  std::map<io::ModelRef, ModelIndex> by_ref_;
  std::vector<io::PhysicalGroup> physicals_;
};

}  // namespace meshswap::db
