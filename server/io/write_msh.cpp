// .msh 4.1 ASCII: header (write_msh_entities.cpp), then $Nodes and $Elements in one block per
// model entity (and element type). Node tags are vertex index + 1; element tags number the
// element_sets in order, so reading back by tag restores every order.
//   $Nodes:    blocks nodes 1 nodes, then per block: dim tag 0 n, n tags, n lines "x y z"
//   $Elements: blocks elements 1 elements, then per block: dim tag type n, n lines "tag v..."
// gmsh's rule for a mesh with physical groups (Mesh.SaveAll = 0): an element on an entity of
// no group is not written. Readers that want a group on every element block (meshio) read
// such a file. We apply it to points and lines, and to the facets when every one of them is
// on an entity of no group that our inference made (ModelEntity::inferred): the usual gmsh
// mesh whose groups are its volumes, whose file listed no facets. A reader infers them again
// with the same tags, as it did from the input (infer_classification.hpp). Facets that a
// file gave are kept, and so are cells: nothing read is lost. In 4.1 a vertex's entity is in
// its node block.
#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "io/writers.hpp"

namespace meshswap::io::detail {
namespace {

void write_nodes(const MeshData& mesh, OutputFile& out) {
  std::map<ModelRef, std::vector<std::size_t>> blocks;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) blocks[mesh.vertex_class[v]].push_back(v);
  const auto n = static_cast<std::int64_t>(mesh.vertex_count());
  out.put("$Nodes\n").put(static_cast<std::int64_t>(blocks.size())).put(" ").put(n).put(" 1 ").put(n).put("\n");
  for (const auto& [ref, vertices] : blocks) put_node_block(out, mesh, ref, vertices, [](std::size_t v) { return v + 1; });
  out.put("$EndNodes\n");
}

struct ElementRef {
  std::int64_t tag;
  const ElementSet* set;
  std::size_t index;
};

/// The entities some physical group holds.
std::set<ModelRef> grouped_entities(const MeshData& mesh) {
  std::set<ModelRef> grouped;
  for (const auto& g : mesh.physicals)
    for (const int t : g.entity_tags) grouped.insert({g.dim, t});
  return grouped;
}

/// Whether the facets are written: always in a mesh of no group; otherwise unless every
/// facet is on an entity of no group that our inference made (see the rule above).
bool facets_written(const MeshData& mesh, const std::set<ModelRef>& grouped) {
  std::set<ModelRef> inferred;
  for (const auto& e : mesh.model)
    if (e.inferred && !grouped.contains(e.ref)) inferred.insert(e.ref);
  return grouped.empty() || !std::all_of(mesh.facet_class.begin(), mesh.facet_class.end(),
                                         [&](const ModelRef& r) { return inferred.contains(r); });
}

void write_elements(const MeshData& mesh, OutputFile& out) {
  const auto sets = element_sets(mesh);
  const auto grouped = grouped_entities(mesh);
  const bool with_facets = facets_written(mesh, grouped);
  const auto written = [&](const ElementSet& set, const ModelRef& ref) {
    if (set.dim() == mesh.dim) return true;
    if (set.dim() == mesh.dim - 1) return with_facets;
    return grouped.empty() || grouped.contains(ref);
  };
  std::map<std::pair<ModelRef, int>, std::vector<ElementRef>> blocks;
  std::int64_t tag = 0;
  for (const auto& set : sets)
    for (std::size_t i = 0; i < set.classes->size(); ++i)
      if (written(set, (*set.classes)[i])) blocks[{(*set.classes)[i], set.type}].push_back({++tag, &set, i});
  out.put("$Elements\n").put(static_cast<std::int64_t>(blocks.size())).put(" ").put(tag).put(" 1 ").put(tag).put("\n");
  for (const auto& [key, elements] : blocks) {
    out.put(static_cast<std::int64_t>(key.first.dim)).put(" ").put(static_cast<std::int64_t>(key.first.tag)).put(" ")
        .put(static_cast<std::int64_t>(key.second)).put(" ").put(static_cast<std::int64_t>(elements.size())).put("\n");
    for (const auto& e : elements) {
      out.put(e.tag);
      for (std::size_t k = 0; k < e.set->nodes; ++k)
        out.put(" ").put(static_cast<std::int64_t>((*e.set->vertices)[e.index * e.set->nodes + k]) + 1);
      out.put("\n");
    }
  }
  out.put("$EndElements\n");
}

}  // namespace

std::vector<ElementSet> element_sets(const MeshData& mesh) {
  const auto d = static_cast<std::size_t>(mesh.dim);
  std::vector<ElementSet> sets{{mesh.dim == 3 ? 4 : 2, d + 1, &mesh.cells, &mesh.cell_class},
                               {mesh.dim == 3 ? 2 : 1, d, &mesh.facets, &mesh.facet_class}};
  for (const auto& lower : mesh.lower)
    sets.push_back({lower.dim == 0 ? 15 : 1, static_cast<std::size_t>(lower.dim + 1), &lower.vertices, &lower.classes});
  return sets;
}

void write_msh(const MeshData& mesh, OutputFile& out) {
  write_msh_header(mesh, out);
  write_nodes(mesh, out);
  write_elements(mesh, out);
}

}  // namespace meshswap::io::detail
