// to_mesh_data: gmsh's nodes and element blocks -> MeshData, ordered by node / element tag.
#include <algorithm>
#include <numeric>
#include <string>

#include "io/gmsh_model.hpp"
#include "io/mesh_file_error.hpp"
#include "io/sorted_tags.hpp"

namespace meshswap::io::detail {
namespace {

constexpr int kPoint = 15, kLine = 1, kTriangle = 2, kTetrahedron = 4;

void check_types(const GmshModel& model, const std::filesystem::path& file) {
  for (const auto& b : model.blocks) {
    if (b.type == kPoint || b.type == kLine || b.type == kTriangle || b.type == kTetrahedron) continue;
    const auto name = model.type_names.count(b.type) ? model.type_names.at(b.type) : std::string("unknown");
    throw MeshFileError(file, "unsupported element type: " + std::to_string(b.type) + " (" + name +
                                  "); only linear triangles and tetrahedra, with lines and points, are supported");
  }
}

int mesh_dimension(const GmshModel& model, const std::filesystem::path& file) {
  auto has = [&](int type) {
    return std::any_of(model.blocks.begin(), model.blocks.end(), [&](const GmshBlock& b) { return b.type == type && !b.tags.empty(); });
  };
  if (has(kTetrahedron)) return 3;
  if (has(kTriangle)) return 2;
  throw MeshFileError(file, "empty mesh: no cells (tetrahedra or triangles)");
}

/// Node tags in increasing order, for lookups from element node tags to vertex indices.
class NodeIndex {
 public:
  NodeIndex(const GmshModel& model, MeshData& mesh, const std::filesystem::path& file) : file_(file) {
    std::vector<std::size_t> order(model.node_tags.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (!std::is_sorted(model.node_tags.begin(), model.node_tags.end()))
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return model.node_tags[a] < model.node_tags[b]; });
    mesh.xyz.reserve(3 * order.size());
    mesh.vertex_class.reserve(order.size());
    tags_.reserve(order.size());
    for (const auto i : order) {
      if (!tags_.tags().empty() && tags_.tags().back() == model.node_tags[i])
        throw MeshFileError(file, "node " + std::to_string(model.node_tags[i]) + " is defined twice");
      tags_.push_back(model.node_tags[i]);
      mesh.xyz.insert(mesh.xyz.end(), &model.coords[3 * i], &model.coords[3 * i] + 3);
      mesh.vertex_class.push_back(model.node_entity[i]);
    }
    tags_.seal();
  }

  std::uint32_t operator()(std::size_t tag, std::size_t element) const {
    if (const auto place = tags_.place(tag)) return static_cast<std::uint32_t>(*place);
    throw MeshFileError(file_, "element " + std::to_string(element) + " names node " + std::to_string(tag) +
                                   ", which the file does not define");
  }

 private:
  SortedTags<std::size_t> tags_;  ///< each once: a vertex's index is its tag's place
  const std::filesystem::path& file_;
};

/// The blocks of `type` in the order of their elements' tags, when each block's tags increase
/// and the blocks' ranges do not interleave (as gmsh and we number elements); empty if not.
std::vector<const GmshBlock*> blocks_in_tag_order(const GmshModel& model, int type) {
  std::vector<const GmshBlock*> blocks;
  for (const auto& b : model.blocks)
    if (b.type == type && !b.tags.empty()) {
      if (!std::is_sorted(b.tags.begin(), b.tags.end())) return {};
      blocks.push_back(&b);
    }
  std::sort(blocks.begin(), blocks.end(), [](const GmshBlock* a, const GmshBlock* b) { return a->tags.front() < b->tags.front(); });
  for (std::size_t i = 1; i < blocks.size(); ++i)
    if (blocks[i - 1]->tags.back() >= blocks[i]->tags.front()) return {};
  return blocks;
}

void append_element(const GmshBlock& block, std::size_t k, const NodeIndex& index, std::vector<std::uint32_t>& vertices,
                    std::vector<ModelRef>& classes) {
  const std::size_t per = block.nodes.size() / block.tags.size();
  for (std::size_t j = 0; j < per; ++j) vertices.push_back(index(block.nodes[k * per + j], block.tags[k]));
  classes.push_back(block.entity);
}

/// The elements of one type from every block, ordered by element tag: block by block where
/// the blocks are runs of tags, else through one list of every element sorted by tag.
void gather(const GmshModel& model, int type, const NodeIndex& index, std::vector<std::uint32_t>& vertices,
            std::vector<ModelRef>& classes) {
  std::size_t count = 0, nodes = 0;
  for (const auto& b : model.blocks)
    if (b.type == type) count += b.tags.size(), nodes += b.nodes.size();
  vertices.reserve(vertices.size() + nodes);
  classes.reserve(classes.size() + count);
  if (const auto blocks = blocks_in_tag_order(model, type); !blocks.empty()) {
    for (const GmshBlock* b : blocks)
      for (std::size_t k = 0; k < b->tags.size(); ++k) append_element(*b, k, index, vertices, classes);
    return;
  }
  struct Element {
    std::size_t tag;
    const GmshBlock* block;
    std::size_t k;
  };
  std::vector<Element> all;
  all.reserve(count);
  for (const auto& b : model.blocks)
    if (b.type == type)
      for (std::size_t k = 0; k < b.tags.size(); ++k) all.push_back({b.tags[k], &b, k});
  std::sort(all.begin(), all.end(), [](const Element& a, const Element& b) { return a.tag < b.tag; });
  for (const auto& e : all) append_element(*e.block, e.k, index, vertices, classes);
}

void add_lower(const GmshModel& model, int type, int dim, const NodeIndex& index, MeshData& mesh) {
  LowerElements lower{dim, {}, {}};
  gather(model, type, index, lower.vertices, lower.classes);
  if (!lower.classes.empty()) mesh.lower.push_back(std::move(lower));
}

void copy_model(const GmshModel& model, MeshData& mesh) {
  mesh.model = model.entities;
  std::sort(mesh.model.begin(), mesh.model.end(), [](const ModelEntity& a, const ModelEntity& b) { return a.ref < b.ref; });
  mesh.physicals = model.physicals;
  for (auto& g : mesh.physicals) std::sort(g.entity_tags.begin(), g.entity_tags.end());
  std::sort(mesh.physicals.begin(), mesh.physicals.end(), [](const PhysicalGroup& a, const PhysicalGroup& b) {
    return a.dim != b.dim ? a.dim < b.dim : a.tag < b.tag;
  });
}

}  // namespace

MeshData to_mesh_data(const GmshModel& model, FileFormat format, const std::filesystem::path& file) {
  check_types(model, file);
  MeshData mesh;
  mesh.dim = mesh_dimension(model, file);
  const NodeIndex index(model, mesh, file);
  gather(model, mesh.dim == 3 ? kTetrahedron : kTriangle, index, mesh.cells, mesh.cell_class);
  copy_model(model, mesh);
  if (format == FileFormat::Vtk) return mesh;
  gather(model, mesh.dim == 3 ? kTriangle : kLine, index, mesh.facets, mesh.facet_class);
  add_lower(model, kPoint, 0, index, mesh);
  if (mesh.dim == 3) add_lower(model, kLine, 1, index, mesh);
  return mesh;
}

}  // namespace meshswap::io::detail
