// merge_facet_copies: see facet_copies.hpp for the rule.
#include "io/facet_copies.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "io/key_runs.hpp"
#include "io/mesh_file_error.hpp"

namespace meshswap::io::detail {
namespace {

/// True if the facet `key` lies between two cells of different regions.
bool is_interface(const MeshData& mesh, const CellFacets& cf, const FacetKey& key) {
  const auto it = first_of_key(cf, key);
  if (it == cf.end() || it + 1 == cf.end() || !same_key((it + 1)->key, key)) return false;
  return mesh.cell_class[it->cell()] != mesh.cell_class[(it + 1)->cell()];
}

std::string describe_refs(const std::vector<ModelRef>& refs) {
  std::string out;
  for (std::size_t i = 0; i < refs.size(); ++i)
    out += (i ? (i + 1 == refs.size() ? " and " : ", ") : "") + std::to_string(refs[i].tag);
  return out;
}

int largest_face_tag(const MeshData& mesh) {
  int largest = 0;
  for (const auto& e : mesh.model)
    if (e.ref.dim == mesh.dim - 1) largest = std::max(largest, e.ref.tag);
  return largest;
}

/// A vertex on a model face none of its listed facets is on moves to the face of the first.
void reclassify_orphaned_vertices(MeshData& mesh) {
  const auto per = static_cast<std::size_t>(mesh.dim);
  std::vector<char> touches_its_face(mesh.vertex_count(), 0);
  for (std::size_t f = 0; f < mesh.facet_count(); ++f)
    for (std::size_t k = 0; k < per; ++k)
      if (const auto v = mesh.facets[f * per + k]; mesh.vertex_class[v] == mesh.facet_class[f]) touches_its_face[v] = 1;
  for (std::size_t f = 0; f < mesh.facet_count(); ++f)
    for (std::size_t k = 0; k < per; ++k) {
      const auto v = mesh.facets[f * per + k];
      if (touches_its_face[v] || mesh.vertex_class[v].dim != mesh.dim - 1) continue;
      mesh.vertex_class[v] = mesh.facet_class[f];
      touches_its_face[v] = 1;
    }
}

void drop_facets(MeshData& mesh, const std::vector<char>& keep) {
  const auto per = static_cast<std::size_t>(mesh.dim);
  std::size_t kept = 0;
  for (std::size_t f = 0; f < keep.size(); ++f) {
    if (!keep[f]) continue;
    std::copy_n(mesh.facets.begin() + static_cast<std::ptrdiff_t>(f * per), per,
                mesh.facets.begin() + static_cast<std::ptrdiff_t>(kept * per));
    mesh.facet_class[kept++] = mesh.facet_class[f];
  }
  mesh.facets.resize(kept * per);
  mesh.facet_class.resize(kept);
}

}  // namespace

FacetCopies merge_facet_copies(MeshData& mesh, const CellFacets& cell_facets,
                               const std::filesystem::path& file) {
  const auto listed = listed_facets_by_key(mesh);
  FacetCopies out;
  std::vector<char> keep(listed.size(), 1);
  std::map<std::pair<int, int>, std::vector<std::size_t>> interfaces;  // (p, q) -> facets named by it
  for_each_key_run(listed, [&](std::size_t first, std::size_t last) {
    if (last - first == 1) return;
    std::vector<ModelRef> refs;
    for (std::size_t i = first; i < last; ++i) {
      refs.push_back(mesh.facet_class[listed[i].facet]);
      if (i > first) keep[listed[i].facet] = 0, ++out.dropped;
    }
    std::sort(refs.begin(), refs.end());
    refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
    if (refs.size() == 1) return;
    if (refs.size() == 2 && is_interface(mesh, cell_facets, listed[first].key)) {
      interfaces[{refs[0].tag, refs[1].tag}].push_back(listed[first].facet);
      return;
    }
    throw MeshFileError(file, "facet " + describe_key(listed[first].key, mesh.dim) + " is listed " + std::to_string(last - first) + " times with the references " +
                                  describe_refs(refs) +
                                  ": copies of a facet with different references are read only as the two sides "
                                  "of an interface between two regions");
  });
  if (out.dropped == 0) return out;
  int tag = largest_face_tag(mesh);
  for (const auto& [pair, facets] : interfaces) {
    const ModelRef face{mesh.dim - 1, ++tag};
    mesh.model.push_back({face, "", {}});
    for (const auto f : facets) mesh.facet_class[f] = face;
    ++out.interface_faces;
  }
  std::sort(mesh.model.begin(), mesh.model.end(), [](const ModelEntity& a, const ModelEntity& b) { return a.ref < b.ref; });
  drop_facets(mesh, keep);
  if (out.interface_faces > 0) reclassify_orphaned_vertices(mesh);
  return out;
}

}  // namespace meshswap::io::detail
