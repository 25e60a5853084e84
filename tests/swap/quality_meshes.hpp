#pragma once
// Small meshes for the quality tests, as flat arrays, every cell positively oriented.
#include <cstdint>
#include <utility>
#include <vector>

#include "geometry/predicates.hpp"

namespace meshswap::quality::test {

struct FlatMesh {
  int dim;
  std::vector<double> xyz;
  std::vector<std::uint32_t> cells;
};

// Swaps two vertices of each cell of negative orientation.
inline void orient_positively(FlatMesh& m) {
  const std::size_t per = static_cast<std::size_t>(m.dim + 1);
  for (std::size_t c = 0; c < m.cells.size(); c += per) {
    const double* p[4] = {};
    for (std::size_t i = 0; i < per; ++i) p[i] = &m.xyz[3 * std::size_t{m.cells[c + i]}];
    const int o = m.dim == 2 ? geom::orient2d(p[0], p[1], p[2])
                             : geom::orient3d(p[0], p[1], p[2], p[3]);
    if (o < 0) std::swap(m.cells[c], m.cells[c + 1]);
  }
}

// Vertex i of the unit cube is (i & 1, i >> 1 & 1, i >> 2 & 1).
inline std::vector<double> unit_cube_corners() {
  std::vector<double> xyz;
  for (int i = 0; i < 8; ++i) {
    xyz.insert(xyz.end(), {double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)});
  }
  return xyz;
}

// The 6 Kuhn tets 0 -> 0+e_a -> 0+e_a+e_b -> 7 along the 6 orders of the axes.
inline FlatMesh cube_in_6_tets() {
  FlatMesh m{3, unit_cube_corners(), {}};
  const int orders[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
  for (const auto& o : orders) {
    m.cells.insert(m.cells.end(), {0u, std::uint32_t(o[0]), std::uint32_t(o[0] + o[1]), 7u});
  }
  orient_positively(m);
  return m;
}

// A regular tet on the corners 1, 2, 4, 7 and the 4 corner tets cut off around it.
inline FlatMesh cube_in_5_tets() {
  FlatMesh m{3, unit_cube_corners(), {1, 2, 4, 7, 0, 1, 2, 4, 3, 1, 2, 7, 5, 1, 4, 7, 6, 2, 4, 7}};
  orient_positively(m);
  return m;
}

// The unit square cut by its diagonal 0-2: 4 co-circular points.
//   3---2
//   | / |
//   0---1
inline FlatMesh square_in_2_triangles() {
  return {2, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, {0, 1, 2, 0, 2, 3}};
}

// A thin rhombus, cut along its long diagonal 0-2 (non-Delaunay) or its short one 1-3.
//         3
//   0 --------- 2
//         1
inline FlatMesh rhombus(bool long_diagonal) {
  FlatMesh m{2, {-1, 0, 0, 0, -0.2, 0, 1, 0, 0, 0, 0.2, 0}, {}};
  m.cells = long_diagonal ? std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}
                          : std::vector<std::uint32_t>{1, 2, 3, 1, 3, 0};
  return m;
}

// Two tets on the face (1,0,0) (0,1,0) (0,0,1) with apexes 3 and 4 on either side. With
// apexes at corners of the unit cube all 5 points lie on its circumsphere.
inline FlatMesh two_tets(const double apex_below[3], const double apex_above[3]) {
  FlatMesh m{3, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 1, 2, 3, 0, 1, 2, 4}};
  m.xyz.insert(m.xyz.end(), apex_below, apex_below + 3);
  m.xyz.insert(m.xyz.end(), apex_above, apex_above + 3);
  orient_positively(m);
  return m;
}

// The same 5 points as three tets around the edge 3-4 (the 2 -> 3 swap of two_tets).
inline FlatMesh three_tets(const double apex_below[3], const double apex_above[3]) {
  FlatMesh m = two_tets(apex_below, apex_above);
  m.cells = {0, 1, 3, 4, 1, 2, 3, 4, 2, 0, 3, 4};
  orient_positively(m);
  return m;
}

}  // namespace meshswap::quality::test
