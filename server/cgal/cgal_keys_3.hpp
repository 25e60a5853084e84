#pragma once
// The keys a view over a CGAL C3T3 gives the 3D swap (swap3d/swap_view_3d.hpp).
//
// CgalFace: CGAL stores no facets; a facet has two names, (cell, i) from either side. Its key
// is its three vertex handles in rising address order (one name for both sides), with a hint:
// a cell that held the facet when the key was made. CGAL reuses a deleted cell's memory, so
// the hint is only a place to look first: it is believed only while it is a live cell that
// holds the three vertices, else the facet is looked for around its vertices.
// CgalModel: a model entity, a region (dim 3, a subdomain index) or a model face (dim 2, a
// surface patch index).
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>

namespace meshswap::cgal {

template <typename VertexHandle, typename CellHandle>
struct CgalFace {
  std::array<VertexHandle, 3> v;  // rising by address
  CellHandle hint;                // checked before use: never trusted to be live
  bool operator==(const CgalFace& o) const { return v == o.v; }
};

/// Three vertex handles in rising address order.
template <typename VertexHandle>
std::array<VertexHandle, 3> rising(VertexHandle a, VertexHandle b, VertexHandle c) {
  const auto less = [](const VertexHandle& x, const VertexHandle& y) { return &*x < &*y; };
  if (less(b, a)) std::swap(a, b);
  if (less(c, b)) std::swap(b, c);
  if (less(b, a)) std::swap(a, b);
  return {a, b, c};
}

/// The key of facet i of cell c (the facet opposite vertex i).
template <typename VertexHandle, typename CellHandle>
CgalFace<VertexHandle, CellHandle> facet_key(CellHandle c, int i) {
  return {rising(c->vertex((i + 1) & 3), c->vertex((i + 2) & 3), c->vertex((i + 3) & 3)), c};
}

template <typename SubdomainIndex, typename SurfacePatchIndex>
struct CgalModel {
  int dim = 3;
  SubdomainIndex region{};     // dim 3
  SurfacePatchIndex patch{};   // dim 2
  bool operator==(const CgalModel&) const = default;
};

}  // namespace meshswap::cgal

template <typename VertexHandle, typename CellHandle>
struct std::hash<meshswap::cgal::CgalFace<VertexHandle, CellHandle>> {
  std::size_t operator()(const meshswap::cgal::CgalFace<VertexHandle, CellHandle>& f) const {
    std::uint64_t h = 0;
    for (const VertexHandle& v : f.v) h = (h ^ reinterpret_cast<std::uintptr_t>(&*v)) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};
