#include "io/cell_facets.hpp"

#include <algorithm>

#include "io/key_order.hpp"

namespace meshswap::io::detail {
namespace {
constexpr int kTetFacets[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
constexpr int kTriFacets[3][2] = {{1, 2}, {2, 0}, {0, 1}};
}  // namespace

FacetKey facet_key(std::span<const std::uint32_t> facet_vertices) {
  FacetKey key{kNoVertex, kNoVertex, kNoVertex};
  std::copy(facet_vertices.begin(), facet_vertices.end(), key.begin());
  std::sort(key.begin(), key.end());
  return key;
}

std::span<const int> local_facet(int dim, int facet) {
  if (dim == 3) return kTetFacets[facet];
  return kTriFacets[facet];
}

std::array<std::uint32_t, 3> cell_facet_vertices(const MeshData& mesh, std::size_t cell, int facet) {
  const auto stride = static_cast<std::size_t>(mesh.dim + 1);
  std::array<std::uint32_t, 3> out{kNoVertex, kNoVertex, kNoVertex};
  const auto local = local_facet(mesh.dim, facet);
  for (std::size_t k = 0; k < local.size(); ++k)
    out[k] = mesh.cells[cell * stride + static_cast<std::size_t>(local[k])];
  return out;
}

std::vector<CellFacet> cell_facets_by_key(const MeshData& mesh) {
  std::vector<CellFacet> out;
  const std::size_t n = mesh.cell_count();
  out.reserve(n * static_cast<std::size_t>(mesh.dim + 1));
  for (std::size_t c = 0; c < n; ++c) {
    for (int f = 0; f <= mesh.dim; ++f) {
      const auto v = cell_facet_vertices(mesh, c, f);
      out.push_back({facet_key(std::span(v.data(), static_cast<std::size_t>(mesh.dim))),
                     static_cast<std::uint32_t>(c), f});
    }
  }
  std::sort(out.begin(), out.end(), [](const CellFacet& a, const CellFacet& b) {
    return key_then_less(a.key, a.cell, b.key, b.cell);
  });
  return out;
}

}  // namespace meshswap::io::detail
