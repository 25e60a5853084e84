#pragma once
// A mesh as sets, for comparing the output of two swaps whatever order their cells are
// listed in: each cell as its sorted vertices with its region, each listed facet (boundary,
// interface) as its sorted vertices with its model entity.
#include <algorithm>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::testing {

struct CellsAndFacets {
  std::set<std::pair<std::vector<std::uint32_t>, io::ModelRef>> cells, facets;
  bool operator==(const CellsAndFacets&) const = default;
};

inline CellsAndFacets as_sets(const io::MeshData& d) {
  CellsAndFacets out;
  const auto add = [](auto& set, const std::vector<std::uint32_t>& flat, std::size_t per, std::size_t i,
                      io::ModelRef model) {
    std::vector<std::uint32_t> t(flat.begin() + static_cast<std::ptrdiff_t>(per * i),
                                 flat.begin() + static_cast<std::ptrdiff_t>(per * (i + 1)));
    std::sort(t.begin(), t.end());
    set.emplace(t, model);
  };
  const auto per_cell = static_cast<std::size_t>(d.dim + 1), per_facet = static_cast<std::size_t>(d.dim);
  for (std::size_t c = 0; c < d.cell_count(); ++c) add(out.cells, d.cells, per_cell, c, d.cell_class[c]);
  for (std::size_t f = 0; f < d.facet_count(); ++f) add(out.facets, d.facets, per_facet, f, d.facet_class[f]);
  return out;
}

}  // namespace meshswap::testing
