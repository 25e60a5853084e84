// .msh 4.1, text or binary (msh_words.hpp): header (write_msh_entities.cpp), then $Nodes and
// $Elements in one block per model entity (and element type). Node tags are vertex index + 1; element tags number the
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

#include "io/msh_words.hpp"
#include "io/writers.hpp"

namespace meshswap::io::detail {
namespace {

/// The indices i < n that are written, grouped by key_of(i) (keys rising, as a file lists its
/// blocks; indices rising in each). A key usually holds runs of indices: the last one found
/// is tried first.
template <class Key, class KeyOf, class Written>
std::map<Key, std::vector<std::uint32_t>> blocks_by(std::size_t n, KeyOf key_of, Written written) {
  std::map<Key, std::vector<std::uint32_t>> blocks;
  std::vector<std::uint32_t>* last = nullptr;
  Key last_key{};
  for (std::size_t i = 0; i < n; ++i) {
    if (!written(i)) continue;
    const Key key = key_of(i);
    if (last == nullptr || key != last_key) last = &blocks[key], last_key = key;
    last->push_back(static_cast<std::uint32_t>(i));
  }
  return blocks;
}

void write_nodes(const MeshData& mesh, MshWords& out) {
  const auto blocks = blocks_by<ModelRef>(mesh.vertex_count(), [&](std::size_t v) { return mesh.vertex_class[v]; },
                                          [](std::size_t) { return true; });
  const std::uint64_t n = mesh.vertex_count();
  out.begin("Nodes");
  out.u64(blocks.size()).u64(n).u64(1).u64(n).line();
  for (const auto& [ref, vertices] : blocks) put_node_block(out, mesh, ref, vertices, [](std::size_t v) { return v + 1; });
  out.end("Nodes");
}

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

/// The element tags of one set: 1, 2, ... over the written elements of every set, in order.
/// A set written whole (cells; facets, all or none) numbers its element i first + i; only a
/// set written in part (points, lines) keeps a tag per element.
struct SetTags {
  std::int64_t first = 0;
  std::vector<std::int64_t> each;  ///< empty: the set is written whole
  std::int64_t of(std::size_t i) const { return each.empty() ? first + static_cast<std::int64_t>(i) : each[i]; }
};

/// One block of $Elements: elements of one set on one entity.
struct ElementBlock {
  const ElementSet* set = nullptr;
  std::vector<std::uint32_t> members;  ///< indices into the set
  const SetTags* tags = nullptr;
};

void put_element_block(MshWords& out, const ModelRef& entity, const ElementBlock& b) {
  const ElementSet& set = *b.set;
  out.i32(entity.dim).i32(entity.tag).i32(set.type).u64(b.members.size()).line();
  for (const std::uint32_t i : b.members) {
    out.u64(static_cast<std::uint64_t>(b.tags->of(i)));
    const std::uint32_t* v = &(*set.vertices)[std::size_t{i} * set.nodes];
    for (std::size_t k = 0; k < set.nodes; ++k) out.u64(std::uint64_t{v[k]} + 1);
    out.line();
  }
}

void write_elements(const MeshData& mesh, MshWords& out) {
  const auto sets = element_sets(mesh);
  const auto grouped = grouped_entities(mesh);
  const bool with_facets = facets_written(mesh, grouped);
  std::map<std::pair<ModelRef, int>, ElementBlock> blocks;
  std::vector<SetTags> tags(sets.size());
  std::int64_t count = 0;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const ElementSet& set = sets[s];
    const auto& classes = *set.classes;
    const auto written = [&](std::size_t i) {
      if (set.dim() == mesh.dim) return true;
      if (set.dim() == mesh.dim - 1) return with_facets;
      return grouped.empty() || grouped.contains(classes[i]);
    };
    if (set.dim() >= mesh.dim - 1) {
      tags[s].first = count + 1;
      if (written(0)) count += static_cast<std::int64_t>(classes.size());
    } else {
      tags[s].each.assign(classes.size(), 0);
      for (std::size_t i = 0; i < classes.size(); ++i)
        if (written(i)) tags[s].each[i] = ++count;
    }
    for (auto& [ref, members] : blocks_by<ModelRef>(classes.size(), [&](std::size_t i) { return classes[i]; }, written))
      blocks[{ref, set.type}] = ElementBlock{&set, std::move(members), &tags[s]};
  }
  out.begin("Elements");
  out.u64(blocks.size()).u64(static_cast<std::uint64_t>(count)).u64(1).u64(static_cast<std::uint64_t>(count)).line();
  for (const auto& [key, block] : blocks) put_element_block(out, key.first, block);
  out.end("Elements");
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

void write_msh(const MeshData& mesh, OutputFile& file, bool binary) {
  write_msh_header(mesh, file, binary);
  MshWords out(file, binary);
  write_nodes(mesh, out);
  write_elements(mesh, out);
}

}  // namespace meshswap::io::detail
