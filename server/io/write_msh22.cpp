// .msh 2.2 ASCII, the format meshio and older tools read best: every element carries its
// physical group (0 if none) and its elementary entity, so a reader needs no $Entities.
//   $MeshFormat 2.2 0 8 / $PhysicalNames (as 4.1's) / $Nodes n, "tag x y z" /
//   $Elements n, "tag type 2 physical elementary v..." (cells, facets, lower: element_sets)
// What 2.2 cannot hold is lost on the way: the entities' boundaries and names, entities
// without elements, and an entity's membership of a second physical group (an element
// names one: the first, by (dim, tag), that holds its entity).
#include <map>

#include "io/writers.hpp"

namespace meshswap::io::detail {
namespace {

void write_nodes_22(const MeshData& mesh, OutputFile& out) {
  out.put("$Nodes\n").put(static_cast<std::int64_t>(mesh.vertex_count())).put("\n");
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    out.put(static_cast<std::int64_t>(v + 1)).put(" ");
    put_point(out, mesh, v);
    out.put("\n");
  }
  out.put("$EndNodes\n");
}

/// The physical group an element of each entity names: the first that holds the entity.
std::map<ModelRef, int> first_physical(const MeshData& mesh) {
  std::map<ModelRef, int> out;
  for (const auto& g : mesh.physicals)  // sorted by (dim, tag)
    for (const int t : g.entity_tags) out.emplace(ModelRef{g.dim, t}, g.tag);
  return out;
}

void write_elements_22(const MeshData& mesh, OutputFile& out) {
  const auto sets = element_sets(mesh);
  const auto physical = first_physical(mesh);
  std::int64_t count = 0;
  for (const auto& set : sets) count += static_cast<std::int64_t>(set.classes->size());
  out.put("$Elements\n").put(count).put("\n");
  std::int64_t tag = 0;
  for (const auto& set : sets)
    for (std::size_t i = 0; i < set.classes->size(); ++i) {
      const ModelRef entity = (*set.classes)[i];
      const auto p = physical.find(entity);
      out.put(++tag).put(" ").put(static_cast<std::int64_t>(set.type)).put(" 2 ");
      out.put(static_cast<std::int64_t>(p == physical.end() ? 0 : p->second)).put(" ").put(static_cast<std::int64_t>(entity.tag));
      for (std::size_t k = 0; k < set.nodes; ++k) out.put(" ").put(static_cast<std::int64_t>((*set.vertices)[i * set.nodes + k]) + 1);
      out.put("\n");
    }
  out.put("$EndElements\n");
}

}  // namespace

void write_msh22(const MeshData& mesh, OutputFile& out) {
  out.put("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n");
  write_physical_names(mesh, out);
  write_nodes_22(mesh, out);
  write_elements_22(mesh, out);
}

}  // namespace meshswap::io::detail
