// infer_boundary_classification: assembles the steps of infer_steps.hpp into a model.
#include "io/infer_classification.hpp"

#include <algorithm>

#include "io/infer_steps.hpp"

namespace meshswap::io {
namespace {
using namespace detail;

void add_unique(std::vector<int>& tags, int tag) {
  if (std::find(tags.begin(), tags.end(), tag) == tags.end()) tags.push_back(tag);
}

std::vector<int> model_vertex_of(const MeshData& mesh, const InferredSkeleton& skeleton) {
  std::vector<int> out(mesh.vertex_count(), 0);
  for (std::size_t i = 0; i < skeleton.model_vertices.size(); ++i)
    out[skeleton.model_vertices[i]] = static_cast<int>(i + 1);
  return out;
}

/// Model faces (dim-1) with their boundaries: 3D model edges, 2D model vertices.
std::vector<ModelEntity> make_faces(const MeshData& mesh, const InferredFacets& facets,
                                    const FeatureRidges& ridges, const InferredSkeleton& skeleton,
                                    const std::vector<int>& vertex_tag) {
  std::vector<ModelEntity> faces(static_cast<std::size_t>(facets.face_count));
  for (std::size_t i = 0; i < faces.size(); ++i) faces[i].ref = {mesh.dim - 1, static_cast<int>(i + 1)};
  for (std::size_t r = 0; r < ridges.keys.size(); ++r) {
    const int bounding = mesh.dim == 3 ? skeleton.ridge_edge[r] : vertex_tag[ridges.keys[r][0]];
    for (const int f : ridges.face_sets[r]) add_unique(faces[static_cast<std::size_t>(f - 1)].boundary_tags, bounding);
  }
  for (auto& f : faces) std::sort(f.boundary_tags.begin(), f.boundary_tags.end());
  return faces;
}

std::vector<ModelEntity> make_edges(const FeatureRidges& ridges, const InferredSkeleton& skeleton,
                                    const std::vector<int>& vertex_tag) {
  std::vector<ModelEntity> edges(static_cast<std::size_t>(skeleton.edge_count));
  for (std::size_t i = 0; i < edges.size(); ++i) edges[i].ref = {1, static_cast<int>(i + 1)};
  for (std::size_t r = 0; r < ridges.keys.size(); ++r)
    for (const auto v : ridges.keys[r])
      if (vertex_tag[v] != 0) add_unique(edges[static_cast<std::size_t>(skeleton.ridge_edge[r] - 1)].boundary_tags, vertex_tag[v]);
  for (auto& e : edges) std::sort(e.boundary_tags.begin(), e.boundary_tags.end());
  return edges;
}

void bound_regions(std::vector<ModelEntity>& regions, const InferredFacets& facets) {
  for (std::size_t f = 0; f < facets.sides.size(); ++f)
    for (auto& r : regions)
      if (facets.sides[f][0] == r.ref || facets.sides[f][1] == r.ref) add_unique(r.boundary_tags, facets.face[f]);
  for (auto& r : regions) std::sort(r.boundary_tags.begin(), r.boundary_tags.end());
}

std::vector<LowerElements> make_lower(const MeshData& mesh, const FeatureRidges& ridges,
                                      const InferredSkeleton& skeleton) {
  std::vector<LowerElements> out;
  if (!skeleton.model_vertices.empty()) {
    LowerElements points{0, {}, {}};
    for (std::size_t i = 0; i < skeleton.model_vertices.size(); ++i) {
      points.vertices.push_back(skeleton.model_vertices[i]);
      points.classes.push_back({0, static_cast<int>(i + 1)});
    }
    out.push_back(std::move(points));
  }
  if (mesh.dim == 3 && !ridges.keys.empty()) {
    LowerElements lines{1, {}, {}};
    for (std::size_t r = 0; r < ridges.keys.size(); ++r) {
      lines.vertices.insert(lines.vertices.end(), ridges.keys[r].begin(), ridges.keys[r].end());
      lines.classes.push_back({1, skeleton.ridge_edge[r]});
    }
    out.push_back(std::move(lines));
  }
  return out;
}

/// Lowest-dimensional entity touched: model vertex, model edge, face, then region.
std::vector<ModelRef> classify_vertices(const MeshData& mesh, const FeatureRidges& ridges,
                                        const InferredSkeleton& skeleton, const std::vector<int>& vertex_tag,
                                        const std::vector<std::vector<int>>& vertex_faces, ModelRef first_region) {
  std::vector<ModelRef> out(mesh.vertex_count(), first_region);
  std::vector<bool> set(mesh.vertex_count(), false);
  auto put = [&](std::uint32_t v, ModelRef r) {
    if (!set[v]) out[v] = r, set[v] = true;
  };
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v)
    if (vertex_tag[v] != 0) put(v, {0, vertex_tag[v]});
  if (mesh.dim == 3)
    for (std::size_t r = 0; r < ridges.keys.size(); ++r)
      for (const auto v : ridges.keys[r]) put(v, {1, skeleton.ridge_edge[r]});
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v)
    if (!vertex_faces[v].empty()) put(v, {mesh.dim - 1, vertex_faces[v].front()});
  const auto stride = static_cast<std::size_t>(mesh.dim + 1);
  for (std::size_t i = 0; i < mesh.cells.size(); ++i) put(mesh.cells[i], mesh.cell_class[i / stride]);
  return out;
}

/// Drops physical groups below dimension dim, and entities no longer in the model.
void keep_valid_physicals(MeshData& mesh) {
  auto in_model = [&](int dim, int tag) {
    return std::any_of(mesh.model.begin(), mesh.model.end(), [&](const ModelEntity& e) { return e.ref == ModelRef{dim, tag}; });
  };
  std::erase_if(mesh.physicals, [&](PhysicalGroup& g) {
    std::erase_if(g.entity_tags, [&](int t) { return !in_model(g.dim, t); });
    return g.dim < mesh.dim || g.entity_tags.empty();
  });
}

}  // namespace

void infer_boundary_classification(MeshData& mesh) {
  detail::infer_boundary_classification(mesh, cell_facets_by_key(mesh));
}

void detail::infer_boundary_classification(MeshData& mesh, const CellFacets& cell_facets) {
  auto regions = normalize_regions(mesh);
  auto facets = collect_boundary_facets(mesh, cell_facets);
  group_faces(mesh, facets);
  const auto ridges = find_feature_ridges(mesh, facets);
  const auto vertex_faces = faces_at_vertices(mesh, facets);
  const auto skeleton = build_skeleton(mesh, ridges, vertex_faces);
  const auto vertex_tag = model_vertex_of(mesh, skeleton);

  bound_regions(regions, facets);
  const ModelRef first_region = regions.front().ref;
  std::vector<ModelEntity> model;
  for (std::size_t i = 0; i < skeleton.model_vertices.size(); ++i) model.push_back({{0, static_cast<int>(i + 1)}, "", {}});
  if (mesh.dim == 3)
    for (auto& e : make_edges(ridges, skeleton, vertex_tag)) model.push_back(std::move(e));
  for (auto& f : make_faces(mesh, facets, ridges, skeleton, vertex_tag)) model.push_back(std::move(f));
  for (auto& e : model) e.inferred = true;  // every entity below the regions
  for (auto& r : regions) model.push_back(std::move(r));
  for (auto& e : mesh.model)
    if (e.ref.dim > mesh.dim) model.push_back(std::move(e));

  std::sort(model.begin(), model.end(), [](const ModelEntity& a, const ModelEntity& b) { return a.ref < b.ref; });
  mesh.vertex_class = classify_vertices(mesh, ridges, skeleton, vertex_tag, vertex_faces, first_region);
  mesh.facets = std::move(facets.vertices);
  mesh.facet_class.clear();
  for (const int f : facets.face) mesh.facet_class.push_back({mesh.dim - 1, f});
  mesh.lower = make_lower(mesh, ridges, skeleton);
  mesh.model = std::move(model);
  keep_valid_physicals(mesh);
}

}  // namespace meshswap::io
