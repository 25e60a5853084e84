#include "quality/facets.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "quality/flat_mesh.hpp"

namespace meshswap::quality {
namespace {

// A facet is filed under its smallest vertex (its bucket) and told from the other facets
// of the bucket by its other D - 1 vertices (D = dim), sorted and packed into a 64-bit key.
struct Keyed {
  std::uint64_t key;
  FacetId id;
};

// A facet's vertices, from its id (see facets.hpp).
template <int D>
struct Facet {
  std::uint32_t v[D];  // increasing

  Facet(const std::uint32_t* cells, FacetId id) {
    const std::uint32_t* cell = cells + id / (D + 1) * (D + 1);
    int n = 0;
    for (FacetId i = 0; i <= D; ++i) {
      if (i != id % (D + 1)) v[n++] = cell[i];
    }
    for (int i = 1; i < D; ++i) {  // insertion sort: D <= 3
      for (int j = i; j > 0 && v[j] < v[j - 1]; --j) std::swap(v[j], v[j - 1]);
    }
  }
  std::uint64_t key() const {
    if constexpr (D == 2) {
      return v[1];
    } else {
      return std::uint64_t{v[1]} << 32 | v[2];
    }
  }
  [[noreturn]] void non_manifold() const {
    std::string list = std::to_string(v[0]);
    for (int i = 1; i < D; ++i) list += ", " + std::to_string(v[i]);
    throw std::invalid_argument("meshswap::quality: facet (" + list + ") is in more than two " +
                                (D == 2 ? "triangles" : "tetrahedra"));
  }
};

// The buckets of the D + 1 facets of a cell: the cell's smallest vertex, but for the facet
// opposite it, whose bucket is the second smallest.
template <int D>
void cell_buckets(const std::uint32_t* cell, std::uint32_t* bucket) {
  int lo = 0;
  for (int i = 1; i <= D; ++i) lo = cell[i] < cell[lo] ? i : lo;
  std::uint32_t second = std::numeric_limits<std::uint32_t>::max();
  for (int i = 0; i <= D; ++i) second = i != lo ? std::min(second, cell[i]) : second;
  for (int i = 0; i <= D; ++i) bucket[i] = i == lo ? second : cell[lo];
}

// The facet ids of all cells, grouped by bucket: bucket b is ids[start[b], start[b + 1]).
struct Buckets {
  std::vector<FacetId> start;
  std::unique_ptr<FacetId[]> ids;  // not value-initialized: every entry is written once
};

template <int D>
Buckets bucket_facets(const std::vector<std::uint32_t>& cells, std::size_t nverts) {
  Buckets b;
  b.start.assign(nverts + 1, 0);
  b.ids = std::make_unique_for_overwrite<FacetId[]>(cells.size());
  std::uint32_t bucket[D + 1];
  for (std::size_t c = 0; c < cells.size(); c += D + 1) {
    cell_buckets<D>(&cells[c], bucket);
    for (std::uint32_t x : bucket) ++b.start[x + 1];
  }
  for (std::size_t v = 0; v < nverts; ++v) b.start[v + 1] += b.start[v];
  std::vector<FacetId> next(b.start.begin(), b.start.end() - 1);
  for (std::size_t c = 0; c < cells.size(); c += D + 1) {
    cell_buckets<D>(&cells[c], bucket);
    for (FacetId i = 0; i <= D; ++i) b.ids[next[bucket[i]]++] = static_cast<FacetId>(c) + i;
  }
  return b;
}

// A bucket holds a few dozen facets (a vertex's share of the mesh): insertion sort, but for
// the rare crowded vertex.
void sort_by_key(std::vector<Keyed>& run) {
  if (run.size() > 64) {
    std::sort(run.begin(), run.end(), [](Keyed a, Keyed b) { return a.key < b.key; });
    return;
  }
  for (std::size_t i = 1; i < run.size(); ++i) {
    const Keyed x = run[i];
    std::size_t j = i;
    for (; j > 0 && x.key < run[j - 1].key; --j) run[j] = run[j - 1];
    run[j] = x;
  }
}

// Sorted by key, a bucket holds runs of equal facets: a run of one is a boundary facet,
// a run of two an interior one.
template <int D>
void match_bucket(const std::vector<std::uint32_t>& cells, std::vector<Keyed>& run,
                  const InteriorFacetVisitor& visit) {
  sort_by_key(run);
  for (std::size_t i = 0; i < run.size();) {
    std::size_t end = i + 1;
    while (end < run.size() && run[end].key == run[i].key) ++end;
    if (end - i > 2) Facet<D>(cells.data(), run[i].id).non_manifold();
    if (end - i == 2) {
      visit({{std::min(run[i].id, run[i + 1].id), std::max(run[i].id, run[i + 1].id)}});
    }
    i = end;
  }
}

template <int D>
void match(const std::vector<std::uint32_t>& cells, std::size_t nverts,
           const InteriorFacetVisitor& visit) {
  const Buckets b = bucket_facets<D>(cells, nverts);
  std::vector<Keyed> run;
  for (std::size_t v = 0; v < nverts; ++v) {
    run.clear();
    for (FacetId k = b.start[v]; k < b.start[v + 1]; ++k) {
      run.push_back({Facet<D>(cells.data(), b.ids[k]).key(), b.ids[k]});
    }
    match_bucket<D>(cells, run, visit);
  }
}

}  // namespace

void for_each_interior_facet(int dim, std::size_t nverts, const std::vector<std::uint32_t>& cells,
                             const InteriorFacetVisitor& visit) {
  if (cells.size() > std::numeric_limits<FacetId>::max()) {
    throw std::invalid_argument("meshswap::quality: " + std::to_string(cells.size()) +
                                " facets are more than 32-bit facet ids can name");
  }
  check_cells(dim, cells, nverts);
  dim == 2 ? match<2>(cells, nverts, visit) : match<3>(cells, nverts, visit);
}

std::vector<InteriorFacet> interior_facets(int dim, std::size_t nverts,
                                           const std::vector<std::uint32_t>& cells) {
  std::vector<InteriorFacet> out;
  out.reserve(cells.size() / 2);
  for_each_interior_facet(dim, nverts, cells, [&](const InteriorFacet& f) { out.push_back(f); });
  return out;
}

}  // namespace meshswap::quality
