#pragma once
// Small meshes built by hand for the database tests.
//
//   two_tets: the tets (0 1 2 3) and (1 0 2 4) share the face (0 1 2); vertex 3 is above
//   the plane z = 0, vertex 4 below. Both positive. One region (3,1); the six outer
//   faces on model face (2,1).
#include <gtest/gtest.h>

#include "db/convert.hpp"
#include "db/mesh_db.hpp"

namespace meshswap::db::testing {

inline io::MeshData two_tets_data() {
  io::MeshData d;
  d.dim = 3;
  d.xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1, 0.2, 0.2, -1};
  d.model = {{{2, 1}, "skin", {}}, {{3, 1}, "body", {1}}};
  d.vertex_class.assign(5, {2, 1});
  d.cells = {0, 1, 2, 3, 1, 0, 2, 4};
  d.cell_class.assign(2, {3, 1});
  d.facets = {1, 2, 3, 0, 3, 2, 0, 1, 3, 0, 2, 4, 1, 4, 2, 1, 0, 4};
  d.facet_class.assign(6, {2, 1});
  return d;
}

/// A counter-clockwise unit square split by its diagonal 0-2: triangles (0 1 2), (0 2 3).
inline io::MeshData square_data() {
  io::MeshData d;
  d.dim = 2;
  d.xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  d.model = {{{1, 1}, "edge", {}}, {{2, 1}, "square", {1}}};
  d.vertex_class.assign(4, {1, 1});
  d.cells = {0, 1, 2, 0, 2, 3};
  d.cell_class.assign(2, {2, 1});
  d.facets = {0, 1, 1, 2, 2, 3, 3, 0};
  d.facet_class.assign(4, {1, 1});
  return d;
}

inline void expect_valid(const MeshDb& db) {
  const auto problems = db.problems();
  EXPECT_TRUE(problems.empty()) << "first problem: " << (problems.empty() ? "" : problems.front());
}

}  // namespace meshswap::db::testing
