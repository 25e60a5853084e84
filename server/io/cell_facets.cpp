#include "io/cell_facets.hpp"

#include <algorithm>
#include <exception>
#include <functional>
#include <stdexcept>
#include <utility>

#include "io/beside.hpp"
#include "io/key_order.hpp"
#include "io/text_format.hpp"
#include "support/available_cores.hpp"

namespace meshswap::io::detail {
namespace {
constexpr int kTetFacets[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
constexpr int kTriFacets[3][2] = {{1, 2}, {2, 0}, {0, 1}};

/// Threads for a mesh of n cells: one below ~10^5 (a thread costs more than it saves), else
/// the processors this process may run on, at most 4.
std::size_t sorting_threads(std::size_t cells) {
  if (cells < (std::size_t{1} << 17)) return 1;
  return std::min<std::size_t>(swap::available_cores(), 4);
}

/// job(0) .. job(parts - 1), job(0) on this thread and each other beside it; what a job
/// throws is rethrown once all have ended (job(0)'s first, then in part order).
void run_parts(std::size_t parts, const std::function<void(std::size_t)>& job) {
  std::vector<Beside> others;
  others.reserve(parts - 1);
  for (std::size_t p = 1; p < parts; ++p) others.emplace_back([&job, p] { job(p); });
  std::exception_ptr first;
  try {
    job(0);
  } catch (...) {
    first = std::current_exception();
  }
  for (auto& other : others) {
    try {
      other.wait();
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
}

/// [begin, end) of part p of `parts` equal ranges of 0 .. n.
std::pair<std::size_t, std::size_t> part_range(std::size_t n, std::size_t p, std::size_t parts) {
  return {n * p / parts, n * (p + 1) / parts};
}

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
//
// On a large mesh the work is shared among threads (sorting_threads): each counts and then
// places the facets of one range of cells, and then sorts one range of buckets. A bucket is
// filled range after range, that is in cell order, as one thread fills it, and is then sorted
// by (key, cell, local facet), a total order: the result is the same for any thread count.
CellFacets cell_facets_by_key(const MeshData& mesh) {
  const std::size_t n = mesh.cell_count();
  if (n > kMaxCells) throw std::length_error("cell_facets_by_key: more cells than a CellFacet numbers");
  const int facets = mesh.dim + 1;
  const std::size_t vertices = mesh.vertex_count();
  const auto for_each_facet = [&](std::size_t first_cell, std::size_t last_cell, auto fn) {
    for (std::size_t c = first_cell; c < last_cell; ++c) {
      for (int f = 0; f < facets; ++f) {
        const auto v = cell_facet_vertices(mesh, c, f);
        fn(facet_key(std::span(v.data(), static_cast<std::size_t>(mesh.dim))), c, f);
      }
    }
  };
  const std::size_t parts = sorting_threads(n);
  // next[p][v]: first a count of the facets of part p's cells in bucket v, then where the next
  // of them goes.
  std::vector<std::vector<std::size_t>> next(parts);
  run_parts(parts, [&](std::size_t p) {
    next[p].assign(vertices, 0);
    const auto [first, last] = part_range(n, p, parts);
    for_each_facet(first, last, [&](const FacetKey& key, std::size_t, int) {
      if (key[0] >= vertices) throw std::out_of_range("cell_facets_by_key: a cell names a vertex past the last");
      ++next[p][key[0]];
    });
  });
  std::vector<std::size_t> start(vertices + 1, 0);  // where bucket v starts; the end last
  for (std::size_t v = 0, at = 0; v < vertices; ++v) {
    start[v] = at;
    for (auto& counts : next) at += std::exchange(counts[v], at);
    start[v + 1] = at;
  }
  CellFacets out(n * static_cast<std::size_t>(facets));
  const auto by_key_then_cell = [](const CellFacet& a, const CellFacet& b) {
    return key_then_less(a.key, a.cell_and_local, b.key, b.cell_and_local);  // cell, then its local facet
  };
  run_parts(parts, [&](std::size_t p) {
    const auto [first, last] = part_range(n, p, parts);
    for_each_facet(first, last, [&](const FacetKey& key, std::size_t c, int f) {
      out[next[p][key[0]]++] = CellFacet::of(key, static_cast<std::uint32_t>(c), f);
    });
  });
  run_parts(parts, [&](std::size_t p) {
    // The buckets of about a part's share of the facets: from the first starting at or past
    // p / parts of them to the first starting at or past (p + 1) / parts.
    const auto bucket_at = [&](std::size_t q) {
      const std::size_t facet = out.size() * q / parts;
      return static_cast<std::size_t>(std::lower_bound(start.begin(), start.end() - 1, facet) - start.begin());
    };
    const std::size_t first = p == 0 ? 0 : bucket_at(p), last = p + 1 == parts ? vertices : bucket_at(p + 1);
    for (std::size_t v = first; v < last; ++v) {
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(start[v]), out.begin() + static_cast<std::ptrdiff_t>(start[v + 1]),
                by_key_then_cell);
    }
  });
  return out;
}

}  // namespace meshswap::io::detail
