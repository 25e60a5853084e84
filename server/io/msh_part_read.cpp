// read_msh_part: bytes -> structure check -> gmsh -> each piece's parent as the class of its
// nodes and elements, the seams' elements dropped (msh_parts.hpp).
#include <algorithm>
#include <map>
#include <string>

#include "io/file_access.hpp"
#include "io/file_structure.hpp"
#include "io/gmsh_model.hpp"
#include "io/mesh_file_error.hpp"
#include "io/msh_parts.hpp"

namespace meshswap::io {
namespace {
using namespace detail;

constexpr int kPoint = 15, kLine = 1, kTriangle = 2, kTetrahedron = 4;

/// A node's or element's entity as the whole mesh's classification: a piece's parent, a
/// model entity itself.
class Parents {
 public:
  explicit Parents(const GmshModel& model) : model_(model) {}
  ModelRef of(const ModelRef& entity) const {
    if (const auto it = model_.parents.find(entity); it != model_.parents.end()) return it->second;
    return entity;
  }
  bool is_model_entity(const ModelRef& entity) const { return !model_.parents.contains(entity); }

 private:
  const GmshModel& model_;
};

void add_block(const GmshBlock& block, const ModelRef& parent, PartElements& into) {
  into.tags.insert(into.tags.end(), block.tags.begin(), block.tags.end());
  into.nodes.insert(into.nodes.end(), block.nodes.begin(), block.nodes.end());
  into.classes.insert(into.classes.end(), block.tags.size(), parent);
}

/// Each block of a point, line, triangle or tet on a piece of a model entity of its own
/// dimension, under that entity; a seam's (a piece of an entity of higher dimension) dropped.
void add_elements(const GmshModel& model, const Parents& parents, MshPart& part, const std::filesystem::path& file) {
  part.lower.resize(2);
  for (const GmshBlock& b : model.blocks) {
    const ModelRef parent = parents.of(b.entity);
    const int dim = b.type == kTetrahedron ? 3 : b.type == kTriangle ? 2 : b.type == kLine ? 1 : b.type == kPoint ? 0 : -1;
    if (dim < 0) {
      const auto name = model.type_names.count(b.type) ? model.type_names.at(b.type) : std::string("unknown");
      throw MeshFileError(file, "unsupported element type: " + std::to_string(b.type) + " (" + name +
                                    "); only linear triangles and tetrahedra, with lines and points, are supported");
    }
    if (parent.dim != dim) continue;  // a seam between parts
    PartElements& into = dim == 3 ? part.cells : dim == 2 ? part.facets : part.lower[static_cast<std::size_t>(dim)];
    add_block(b, parent, into);
  }
}

void add_model(const GmshModel& model, const Parents& parents, MshPart& part) {
  for (const ModelEntity& e : model.entities)
    if (parents.is_model_entity(e.ref)) part.model.push_back(e);
  std::sort(part.model.begin(), part.model.end(), [](const ModelEntity& a, const ModelEntity& b) { return a.ref < b.ref; });
  for (PhysicalGroup g : model.physicals) {
    std::erase_if(g.entity_tags, [&](int tag) { return !parents.is_model_entity({g.dim, tag}); });
    std::sort(g.entity_tags.begin(), g.entity_tags.end());
    if (!g.entity_tags.empty()) part.physicals.push_back(std::move(g));
  }
  std::sort(part.physicals.begin(), part.physicals.end(),
            [](const PhysicalGroup& a, const PhysicalGroup& b) { return std::pair(a.dim, a.tag) < std::pair(b.dim, b.tag); });
}

}  // namespace

std::filesystem::path part_file(const std::filesystem::path& whole, std::size_t part) {
  std::filesystem::path name = whole;
  name.replace_filename(whole.stem().string() + "_" + std::to_string(part) + whole.extension().string());
  return name;
}

MshPart read_msh_part(const std::filesystem::path& file) {
  if (format_of(file) != FileFormat::Msh) throw MeshFileError(file, "a part of a partitioned mesh is a .msh file");
  MshPart part;
  GmshModel model;
  {
    const FileBytes bytes = read_file_bytes(file);
    std::optional<MshPartitions> partitions;
    auto collected = read_msh_structure(bytes, file, gmsh_nodes_per_type, &partitions);
    if (!partitions || partitions->parts < 1)
      throw MeshFileError(file, "not a part of a partitioned mesh (it has no $PartitionedEntities section of .msh 4.1)");
    if (partitions->ghosts != 0)
      throw MeshFileError(file, "the part holds ghost cells (gmsh's Mesh.PartitionCreateGhostCells), which are not read");
    part.parts = static_cast<std::size_t>(partitions->parts);
    model = collected ? std::move(*collected) : load_with_gmsh(file);  // gmsh only for what we do not parse
  }
  const Parents parents(model);
  part.node_tags.assign(model.node_tags.begin(), model.node_tags.end());
  part.xyz.assign(model.coords.begin(), model.coords.end());
  part.node_class.reserve(model.node_entity.size());
  for (const ModelRef& e : model.node_entity) part.node_class.push_back(parents.of(e));
  add_elements(model, parents, part, file);
  add_model(model, parents, part);
  return part;
}

}  // namespace meshswap::io
