#include "io/cell_facets.hpp"

#include <algorithm>
#include <stdexcept>

#include "io/key_order.hpp"
#include "io/text_format.hpp"

namespace meshswap::io::detail {
namespace {
constexpr int kTetFacets[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
constexpr int kTriFacets[3][2] = {{1, 2}, {2, 0}, {0, 1}};
}  // namespace

std::vector<ListedFacet> listed_facets_by_key(const MeshData& mesh) {
  const auto per = static_cast<std::size_t>(mesh.dim);
  std::vector<ListedFacet> out(mesh.facet_count());
  for (std::size_t f = 0; f < out.size(); ++f) out[f] = {facet_key(std::span(mesh.facets).subspan(f * per, per)), f};
  std::sort(out.begin(), out.end(),
            [](const ListedFacet& a, const ListedFacet& b) { return key_then_less(a.key, a.facet, b.key, b.facet); });
  return out;
}

std::string describe_key(const FacetKey& key, int dim) {
  return "(" + join_indices(std::span(key.data(), static_cast<std::size_t>(dim))) + ")";
}

FacetKey facet_key(std::span<const std::uint32_t> facet_vertices) {
  FacetKey key{kNoVertex, kNoVertex, kNoVertex};
  for (std::size_t k = 0; k < facet_vertices.size(); ++k) key[k] = facet_vertices[k];
  // Three compare-exchanges sort three values (a call of std::sort costs more than the sort).
  const auto order = [&key](std::size_t i, std::size_t j) {
    if (key[j] < key[i]) std::swap(key[i], key[j]);
  };
  order(0, 1), order(1, 2), order(0, 1);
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

// A counting sort by the key's first (smallest) vertex, then a sort of each bucket by the
// rest of the key and the cell: the order of one std::sort by (key, cell), at a fraction of
// its cost on a large mesh (each bucket holds the few facets whose smallest vertex is v,
// ~20 in a tet mesh, and is sorted in cache). The keys are made twice (to count, then to
// place) rather than stored in a second array of the same size.
CellFacets cell_facets_by_key(const MeshData& mesh) {
  const std::size_t n = mesh.cell_count();
  if (n > kMaxCells) throw std::length_error("cell_facets_by_key: more cells than a CellFacet numbers");
  const int facets = mesh.dim + 1;
  const auto for_each_facet = [&](auto fn) {
    for (std::size_t c = 0; c < n; ++c) {
      for (int f = 0; f < facets; ++f) {
        const auto v = cell_facet_vertices(mesh, c, f);
        fn(facet_key(std::span(v.data(), static_cast<std::size_t>(mesh.dim))), c, f);
      }
    }
  };
  std::vector<std::size_t> start(mesh.vertex_count() + 1, 0);  // first a count per vertex
  for_each_facet([&](const FacetKey& key, std::size_t, int) {
    if (key[0] >= mesh.vertex_count()) throw std::out_of_range("cell_facets_by_key: a cell names a vertex past the last");
    ++start[key[0] + 1];
  });
  for (std::size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  CellFacets out(n * static_cast<std::size_t>(facets));
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for_each_facet([&](const FacetKey& key, std::size_t c, int f) {
    out[next[key[0]]++] = CellFacet::of(key, static_cast<std::uint32_t>(c), f);
  });
  const auto by_key_then_cell = [](const CellFacet& a, const CellFacet& b) {
    return key_then_less(a.key, a.cell_and_local, b.key, b.cell_and_local);  // cell, then its local facet
  };
  for (std::size_t v = 0; v + 1 < start.size(); ++v) {
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(start[v]), out.begin() + static_cast<std::ptrdiff_t>(start[v + 1]),
              by_key_then_cell);
  }
  return out;
}

}  // namespace meshswap::io::detail
