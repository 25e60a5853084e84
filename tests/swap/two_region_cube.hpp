#pragma once
// A random cube in two regions, for the 3D swap tests.
#include <algorithm>
#include <array>
#include <map>
#include <vector>

#include "gen/random_cube.hpp"
#include "io/mesh_data.hpp"

namespace meshswap::testing {

/// random_cube with the cells whose centroid has x > 0 moved to a second region (3, 2), and
/// the faces between the regions listed on a new model face (2, 7).
inline io::MeshData two_region_cube(std::size_t points, std::uint64_t seed) {
  io::MeshData d = gen::random_cube(points, seed);
  for (std::size_t c = 0; c < d.cell_count(); ++c) {
    double x = 0;
    for (int k = 0; k < 4; ++k) x += d.xyz[3 * d.cells[4 * c + k]];
    if (x > 0) d.cell_class[c] = {3, 2};
  }
  std::map<std::array<std::uint32_t, 3>, std::vector<std::size_t>> sides;
  for (std::size_t c = 0; c < d.cell_count(); ++c) {
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::uint32_t, 3> f;
      int k = 0;
      for (int j = 0; j < 4; ++j) if (j != skip) f[k++] = d.cells[4 * c + j];
      std::sort(f.begin(), f.end());
      sides[f].push_back(c);
    }
  }
  for (const auto& [f, cells] : sides) {
    if (cells.size() == 2 && d.cell_class[cells[0]] != d.cell_class[cells[1]]) {
      d.facets.insert(d.facets.end(), f.begin(), f.end());
      d.facet_class.push_back({2, 7});
      for (std::uint32_t v : f) d.vertex_class[v] = {2, 7};
    }
  }
  for (io::ModelEntity& e : d.model) {
    if (e.ref == io::ModelRef{3, 1}) e.boundary_tags.clear();  // now bounded by faces of both kinds
  }
  d.model.push_back({{2, 7}, "interface", {}});
  d.model.push_back({{3, 2}, "right", {}});
  return d;
}

}  // namespace meshswap::testing
