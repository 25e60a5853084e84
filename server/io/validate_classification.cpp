// check_classification: every ModelRef names an entry of the model, of the right dimension.
#include <algorithm>
#include <string>
#include <vector>

#include "io/mesh_file_error.hpp"
#include "io/validate_steps.hpp"

namespace meshswap::io::detail {
namespace {

std::string describe(ModelRef r) {
  return "(" + std::to_string(r.dim) + ", " + std::to_string(r.tag) + ")";
}

class ModelIndex {
 public:
  ModelIndex(const MeshData& mesh, const std::filesystem::path& file) : file_(file) {
    for (const auto& e : mesh.model) refs_.push_back(e.ref);
    std::sort(refs_.begin(), refs_.end());
    for (std::size_t i = 0; i < refs_.size(); ++i) {
      if (refs_[i].dim < 0 || refs_[i].dim > 3)
        throw MeshFileError(file_, "model entity " + describe(refs_[i]) + " has dimension outside 0..3");
      if (i > 0 && refs_[i] == refs_[i - 1])
        throw MeshFileError(file_, "model entity " + describe(refs_[i]) + " is listed twice");
    }
  }

  bool has(ModelRef r) const { return std::binary_search(refs_.begin(), refs_.end(), r); }

  /// The thing `what()` names (e.g. "cell 4") must be classified on an existing entity of
  /// dimension `dim`.
  template <class What>
  void require(ModelRef r, int dim, What&& what) const {
    if (r.dim != dim)
      throw MeshFileError(file_, what() + " is classified on " + describe(r) +
                                     ", not on a model entity of dimension " + std::to_string(dim));
    if (!has(r))
      throw MeshFileError(file_, what() + " is classified on " + describe(r) + ", which is not in the model");
  }

 private:
  std::vector<ModelRef> refs_;
  const std::filesystem::path& file_;
};

void check_list(const ModelIndex& index, const std::vector<ModelRef>& classes, int dim, const char* what) {
  for (std::size_t i = 0; i < classes.size(); ++i)
    index.require(classes[i], dim, [&] { return std::string(what) + " " + std::to_string(i); });
}

void check_model_relations(const MeshData& mesh, const ModelIndex& index) {
  for (const auto& e : mesh.model)
    for (const int t : e.boundary_tags)
      index.require({e.ref.dim - 1, t}, e.ref.dim - 1,
                    [&] { return "the boundary of model entity " + describe(e.ref); });
  for (const auto& g : mesh.physicals)
    for (const int t : g.entity_tags)
      index.require({g.dim, t}, g.dim,
                    [&] { return "an entity of physical group " + describe({g.dim, g.tag}); });
}

}  // namespace

void check_classification(const MeshData& mesh, const std::filesystem::path& file) {
  const ModelIndex index(mesh, file);
  for (std::size_t v = 0; v < mesh.vertex_class.size(); ++v)
    index.require(mesh.vertex_class[v], mesh.vertex_class[v].dim, [&] { return "vertex " + std::to_string(v); });
  check_list(index, mesh.cell_class, mesh.dim, "cell");
  check_list(index, mesh.facet_class, mesh.dim - 1, "facet");
  for (const auto& lower : mesh.lower)
    check_list(index, lower.classes, lower.dim, lower.dim == 0 ? "point element" : "line element");
  check_model_relations(mesh, index);
}

}  // namespace meshswap::io::detail
