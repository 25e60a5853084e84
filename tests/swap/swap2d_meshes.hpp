#pragma once
// 2D test meshes built with CGAL (independent of the code under test):
//  - a triangulation of random points that is NOT Delaunay: CGAL's Triangulation_2 inserts
//    points without flipping, so its triangles are whatever the insertion order makes;
//  - the Delaunay triangulation of the same points, as the answer to compare with.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_2.h>

#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::testing {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangulation = CGAL::Triangulation_2<K>;
using Delaunay = CGAL::Delaunay_triangulation_2<K>;
using CellSet = std::set<std::array<std::uint32_t, 3>>;

inline std::vector<K::Point_2> random_points(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<K::Point_2> pts;
  for (std::size_t i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng));
  return pts;
}

/// The triangles of a CGAL triangulation as sorted vertex-index triples.
template <typename Tr>
CellSet cells_of(const Tr& tr, const std::map<K::Point_2, std::uint32_t>& index) {
  CellSet out;
  for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
    std::array<std::uint32_t, 3> t{index.at(f->vertex(0)->point()), index.at(f->vertex(1)->point()),
                                   index.at(f->vertex(2)->point())};
    std::sort(t.begin(), t.end());
    out.insert(t);
  }
  return out;
}

/// One region (2,1); the convex hull edges on model edge (1,1); every vertex on the region
/// except hull vertices, on the model edge.
inline io::MeshData mesh_of(const Triangulation& tr, const std::vector<K::Point_2>& pts,
                            std::map<K::Point_2, std::uint32_t>& index) {
  io::MeshData d;
  d.dim = 2;
  d.model = {{{1, 1}, "hull", {}}, {{2, 1}, "domain", {1}}};
  for (const auto& p : pts) {
    index.emplace(p, static_cast<std::uint32_t>(d.vertex_count()));
    d.xyz.insert(d.xyz.end(), {p.x(), p.y(), 0.0});
    d.vertex_class.push_back({2, 1});
  }
  for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
    for (int i = 0; i < 3; ++i) d.cells.push_back(index.at(f->vertex(i)->point()));  // CGAL: counter-clockwise
    d.cell_class.push_back({2, 1});
    for (int i = 0; i < 3; ++i) {
      if (!tr.is_infinite(f->neighbor(i))) continue;
      const std::uint32_t a = index.at(f->vertex(f->ccw(i))->point()), b = index.at(f->vertex(f->cw(i))->point());
      d.facets.insert(d.facets.end(), {a, b});
      d.facet_class.push_back({1, 1});
      d.vertex_class[a] = d.vertex_class[b] = {1, 1};
    }
  }
  return d;
}

}  // namespace meshswap::testing

namespace meshswap::testing {

/// A two-material mesh with a hole, from a non-Delaunay triangulation of random points:
/// triangles whose centroid is within 0.35 of the origin are removed (the hole); the others
/// are region (2,1) if their centroid has x < 0, else (2,2). Model edges: (1,1) the hull and
/// the hole's rim, (1,2) the interface between the regions.
inline io::MeshData two_material_mesh_with_hole(std::size_t n, unsigned seed) {
  const auto pts = random_points(n, seed);
  Triangulation tr(pts.begin(), pts.end());
  std::map<K::Point_2, std::uint32_t> index;
  const io::MeshData all = mesh_of(tr, pts, index);
  io::MeshData d;
  d.dim = 2;
  d.xyz = all.xyz;
  d.model = {{{1, 1}, "rim", {}}, {{1, 2}, "interface", {}}, {{2, 1}, "left", {1, 2}}, {{2, 2}, "right", {1, 2}}};
  d.vertex_class.assign(all.vertex_count(), {2, 1});
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<int>> edge_regions;
  for (std::size_t c = 0; c < all.cell_count(); ++c) {
    const std::uint32_t* t = &all.cells[3 * c];
    double cx = 0, cy = 0;
    for (int k = 0; k < 3; ++k) cx += all.xyz[3 * t[k]] / 3, cy += all.xyz[3 * t[k] + 1] / 3;
    if (cx * cx + cy * cy < 0.35 * 0.35) continue;
    const int region = cx < 0 ? 1 : 2;
    d.cells.insert(d.cells.end(), t, t + 3);
    d.cell_class.push_back({2, region});
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[(k + 1) % 3], b = t[(k + 2) % 3];
      edge_regions[{std::min(a, b), std::max(a, b)}].push_back(region);
      if (region == 2) d.vertex_class[a] = d.vertex_class[b] = {2, 2};
    }
  }
  for (const auto& [edge, regions] : edge_regions) {
    const bool rim = regions.size() == 1, interface = regions.size() == 2 && regions[0] != regions[1];
    if (!rim && !interface) continue;
    d.facets.insert(d.facets.end(), {edge.first, edge.second});
    d.facet_class.push_back({1, rim ? 1 : 2});
    d.vertex_class[edge.first] = d.vertex_class[edge.second] = {1, rim ? 1 : 2};
  }
  return d;
}

}  // namespace meshswap::testing
