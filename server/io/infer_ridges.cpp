// facet_ridges, find_feature_ridges, faces_at_vertices, build_skeleton.
#include <algorithm>

#include "io/cell_facets.hpp"
#include "io/infer_steps.hpp"
#include "io/key_order.hpp"
#include "io/union_find.hpp"

namespace meshswap::io::detail {
namespace {

void sort_unique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// 3D: is mesh vertex v a model vertex? (`incident`: its feature ridges.)
///   an end of a chain (1 feature edge), a junction (3 or more), a change of face set (2 edges
///   with different faces around them), or a pinch (faces touching at v without an edge).
bool is_model_vertex(const std::vector<std::size_t>& incident, const FeatureRidges& ridges,
                     std::size_t faces_at_v) {
  if (incident.empty()) return faces_at_v >= 2;
  if (incident.size() != 2) return true;
  return ridges.face_sets[incident[0]] != ridges.face_sets[incident[1]];
}

InferredSkeleton build_skeleton_3d(const MeshData& mesh, const FeatureRidges& ridges,
                                   const std::vector<std::vector<int>>& vertex_faces) {
  std::vector<std::vector<std::size_t>> incident(mesh.vertex_count());
  for (std::size_t r = 0; r < ridges.keys.size(); ++r)
    for (const auto v : ridges.keys[r]) incident[v].push_back(r);
  InferredSkeleton out;
  UnionFind chains(ridges.keys.size());
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    if (is_model_vertex(incident[v], ridges, vertex_faces[v].size())) out.model_vertices.push_back(v);
    else if (incident[v].size() == 2) chains.unite(incident[v][0], incident[v][1]);
  }
  out.ridge_edge = chains.labels(out.edge_count);
  return out;
}

}  // namespace

std::vector<RidgeEntry> facet_ridges(const MeshData& mesh, const InferredFacets& facets) {
  const auto per = static_cast<std::size_t>(mesh.dim);
  std::vector<RidgeEntry> out;
  out.reserve(facets.vertices.size());
  for (std::size_t f = 0; f < facets.sides.size(); ++f) {
    const std::uint32_t* v = &facets.vertices[f * per];
    for (std::size_t k = 0; k < per; ++k) {
      std::array<std::uint32_t, 2> key{v[k], mesh.dim == 3 ? v[(k + 1) % per] : kNoVertex};
      if (key[0] > key[1]) std::swap(key[0], key[1]);
      out.push_back({key, static_cast<std::uint32_t>(f)});
    }
  }
  std::sort(out.begin(), out.end(), [](const RidgeEntry& a, const RidgeEntry& b) {
    return key_then_less(a.key, a.facet, b.key, b.facet);
  });
  return out;
}

FeatureRidges find_feature_ridges(const MeshData& mesh, const InferredFacets& facets) {
  const auto ridges = facet_ridges(mesh, facets);
  FeatureRidges out;
  for_each_key_run(ridges, [&](std::size_t first, std::size_t last) {
    std::vector<int> faces;
    for (std::size_t i = first; i < last; ++i) faces.push_back(facets.face[ridges[i].facet]);
    sort_unique(faces);
    if (faces.size() < 2) return;
    out.keys.push_back(ridges[first].key);
    out.face_sets.push_back(std::move(faces));
  });
  return out;
}

std::vector<std::vector<int>> faces_at_vertices(const MeshData& mesh, const InferredFacets& facets) {
  const auto per = static_cast<std::size_t>(mesh.dim);
  std::vector<std::vector<int>> out(mesh.vertex_count());
  for (std::size_t i = 0; i < facets.vertices.size(); ++i) out[facets.vertices[i]].push_back(facets.face[i / per]);
  for (auto& faces : out) sort_unique(faces);
  return out;
}

InferredSkeleton build_skeleton(const MeshData& mesh, const FeatureRidges& ridges,
                                const std::vector<std::vector<int>>& vertex_faces) {
  if (mesh.dim == 3) return build_skeleton_3d(mesh, ridges, vertex_faces);
  InferredSkeleton out;  // 2D: a feature ridge is a vertex where different curves meet
  for (const auto& key : ridges.keys) out.model_vertices.push_back(key[0]);
  return out;
}

}  // namespace meshswap::io::detail
