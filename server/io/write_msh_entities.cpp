// .msh 4.1: $MeshFormat, $PhysicalNames and $Entities (text or binary: msh_words.hpp).
//   $Entities: counts of points curves surfaces volumes, then per entity
//     point:  tag x y z  nPhysical physical...
//     other:  tag minx miny minz maxx maxy maxz  nPhysical physical...  nBounding bounding...
#include <algorithm>
#include <array>
#include <limits>
#include <map>

#include "io/msh_words.hpp"
#include "io/writers.hpp"

namespace meshswap::io::detail {
namespace {

}  // namespace

/// Bounding boxes of the vertices on (classified on, or of elements on) each entity.
std::map<ModelRef, EntityInfo> entity_infos(const MeshData& mesh) {
  std::map<ModelRef, EntityInfo> info;
  for (const auto& e : mesh.model) info[e.ref];
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) info[mesh.vertex_class[v]].add(&mesh.xyz[3 * v]);
  for (const auto& set : element_sets(mesh))
    for (std::size_t i = 0; i < set.vertices->size(); ++i)
      info[(*set.classes)[i / set.nodes]].add(&mesh.xyz[3 * static_cast<std::size_t>((*set.vertices)[i])]);
  for (const auto& g : mesh.physicals)
    for (const int t : g.entity_tags) info[{g.dim, t}].physicals.push_back(g.tag);
  return info;
}

namespace {

void put_tags(MshWords& out, const std::vector<int>& tags) {
  out.u64(tags.size());
  for (const int t : tags) out.i32(t);
}

void put_entity(MshWords& out, const ModelEntity& e, const EntityInfo& info) {
  const bool point = e.ref.dim == 0;
  out.i32(e.ref.tag);
  const int coordinates = point ? 3 : 6;
  for (int k = 0; k < coordinates; ++k)
    out.f64(info.empty() ? 0.0 : (k < 3 ? info.lo[static_cast<std::size_t>(k)] : info.hi[static_cast<std::size_t>(k - 3)]));
  put_tags(out, info.physicals);
  if (!point) put_tags(out, e.boundary_tags);
  out.line();
}

}  // namespace

void write_physical_names(const MeshData& mesh, OutputFile& out) {
  const auto named = std::count_if(mesh.physicals.begin(), mesh.physicals.end(), [](const PhysicalGroup& g) { return !g.name.empty(); });
  if (named == 0) return;
  for (const auto& g : mesh.physicals)
    if (g.name.find_first_of("\"\n") != std::string::npos)
      out.refuse("physical group name '" + g.name + "' holds a double quote or a line break, which .msh cannot");
  out.put("$PhysicalNames\n").put(static_cast<std::int64_t>(named)).put("\n");
  for (const auto& g : mesh.physicals)
    if (!g.name.empty())
      out.put(static_cast<std::int64_t>(g.dim)).put(" ").put(static_cast<std::int64_t>(g.tag)).put(" \"").put(g.name).put("\"\n");
  out.put("$EndPhysicalNames\n");
}

void write_msh_header(const MeshData& mesh, OutputFile& file, bool binary) {
  file.put(binary ? "$MeshFormat\n4.1 1 8\n" : "$MeshFormat\n4.1 0 8\n");
  if (binary) file.put_bytes(std::int32_t{1}).put("\n");  // the byte order: 1 as this machine writes it
  file.put("$EndMeshFormat\n");
  write_physical_names(mesh, file);
  const auto info = entity_infos(mesh);
  std::array<std::uint64_t, 4> counts{};
  for (const auto& e : mesh.model) ++counts[static_cast<std::size_t>(e.ref.dim)];
  MshWords out(file, binary);
  out.begin("Entities");
  for (const auto c : counts) out.u64(c);
  out.line();
  for (int d = 0; d < 4; ++d)
    for (const auto& e : mesh.model)
      if (e.ref.dim == d) put_entity(out, e, info.at(e.ref));
  out.end("Entities");
}

}  // namespace meshswap::io::detail
