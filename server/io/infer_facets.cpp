// normalize_regions, collect_boundary_facets, group_faces.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "io/cell_facets.hpp"
#include "io/infer_classification.hpp"
#include "io/infer_steps.hpp"
#include "io/union_find.hpp"

namespace meshswap::io::detail {
namespace {

bool cells_on_regions(const MeshData& mesh) {
  if (mesh.cell_class.size() != mesh.cell_count()) return false;
  std::vector<ModelRef> regions;
  for (const auto& e : mesh.model)
    if (e.ref.dim == mesh.dim) regions.push_back(e.ref);
  std::sort(regions.begin(), regions.end());
  return std::all_of(mesh.cell_class.begin(), mesh.cell_class.end(), [&](ModelRef r) {
    return std::binary_search(regions.begin(), regions.end(), r);
  });
}

struct FacetSite {
  std::uint32_t cell;
  int local;
  ModelRef other;
};

/// Orientation normal of facet f: 3D the right-hand normal, 2D the edge's right-hand normal.
std::array<double, 3> facet_normal(const MeshData& mesh, const InferredFacets& facets, std::size_t f) {
  const auto per = static_cast<std::size_t>(mesh.dim);
  auto p = [&](std::size_t k) { return &mesh.xyz[3 * static_cast<std::size_t>(facets.vertices[f * per + k])]; };
  const double* a = p(0);
  const double* b = p(1);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  if (mesh.dim == 2) return {u[1], -u[0], 0.0};
  const double* c = p(2);
  const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
}

/// n divided by its largest component's magnitude (a normal of a facet of no area stays 0):
/// the angle below then squares products of two components of 1 at most, at any scale.
std::array<double, 3> unit_scaled(const std::array<double, 3>& n) {
  const double largest = std::max({std::abs(n[0]), std::abs(n[1]), std::abs(n[2])});
  if (largest == 0) return n;
  return {n[0] / largest, n[1] / largest, n[2] / largest};
}

double angle_degrees(const std::array<double, 3>& n_given, const std::array<double, 3>& m_given) {
  const auto n = unit_scaled(n_given), m = unit_scaled(m_given);
  const double cx = n[1] * m[2] - n[2] * m[1];
  const double cy = n[2] * m[0] - n[0] * m[2];
  const double cz = n[0] * m[1] - n[1] * m[0];
  const double dot = n[0] * m[0] + n[1] * m[1] + n[2] * m[2];
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot) * 180.0 / std::numbers::pi;
}

}  // namespace

std::vector<ModelEntity> normalize_regions(MeshData& mesh) {
  std::vector<ModelEntity> regions;
  if (cells_on_regions(mesh)) {
    for (const auto& e : mesh.model)
      if (e.ref.dim == mesh.dim) regions.push_back({e.ref, e.name, {}});
    return regions;
  }
  mesh.cell_class.assign(mesh.cell_count(), ModelRef{mesh.dim, 1});
  regions.push_back({ModelRef{mesh.dim, 1}, "", {}});
  return regions;
}

InferredFacets collect_boundary_facets(const MeshData& mesh, const CellFacets& cf) {
  std::vector<FacetSite> sites;
  for_each_key_run(cf, [&](std::size_t first, std::size_t last) {
    if (last - first == 1) {
      sites.push_back({cf[first].cell(), cf[first].local(), kOutside});
      return;
    }
    const CellFacet& a = cf[first];
    const CellFacet& b = cf[first + 1];
    const ModelRef ra = mesh.cell_class[a.cell()], rb = mesh.cell_class[b.cell()];
    if (ra == rb) return;
    sites.push_back(ra < rb ? FacetSite{a.cell(), a.local(), rb} : FacetSite{b.cell(), b.local(), ra});
  });
  // In key order (cf's): so the faces' tags follow their vertices, not the cells' order, and
  // a swapped mesh whose boundary is fixed is classified again with the same tags.
  InferredFacets out;
  for (const auto& s : sites) {
    const auto v = cell_facet_vertices(mesh, s.cell, s.local);
    out.vertices.insert(out.vertices.end(), v.begin(), v.begin() + mesh.dim);
    out.sides.push_back({mesh.cell_class[s.cell], s.other});
  }
  return out;
}

void group_faces(const MeshData& mesh, InferredFacets& facets) {
  const auto ridges = facet_ridges(mesh, facets);
  UnionFind sets(facets.sides.size());
  for_each_key_run(ridges, [&](std::size_t first, std::size_t last) {
    for (std::size_t a = first; a < last; ++a)
      for (std::size_t b = a + 1; b < last; ++b) {
        const auto fa = ridges[a].facet, fb = ridges[b].facet;
        if (facets.sides[fa] == facets.sides[fb] &&
            angle_degrees(facet_normal(mesh, facets, fa), facet_normal(mesh, facets, fb)) < kFlatnessToleranceDegrees)
          sets.unite(fa, fb);
      }
  });
  facets.face = sets.labels(facets.face_count);
}

}  // namespace meshswap::io::detail
