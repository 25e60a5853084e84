#pragma once
// random_cube: a deliberately poor tetrahedral mesh of the cube [-1,1]^3, like the paper's
// Rand1/Rand2 meshes. The cube is split into Kuhn's 6 tetrahedra (see cube_model.hpp), then
// random points strictly inside are inserted one at a time, each by splitting the tet that
// strictly contains it into 4. Never a swap. So:
//   cells  = 6 + 3 * points, all positive, one region (3, 1);
//   vertices = 8 corners (indices 0..7, on model vertices (0, 1..8)), then the points in the
//     order they were inserted (on the region);
//   facets = the 12 triangles of the cube's faces, oriented outwards, on model faces (2, 1..6);
//   lower  = the 8 corners as points, then the 12 cube edges as lines on model edges (1, 1..12);
//   model  = 8 vertices, 12 edges, 6 faces, 1 region, with boundary relations, by (dim, tag);
//   physicals = "boundary" (2, 1: all six faces) and "domain" (3, 1).
//
// Points: std::mt19937_64(seed), three draws per point, converted exactly (random_points.hpp);
// inserted in BRIO order (insertion_order.hpp), located by a remembering stochastic walk from
// the last tet created, with exact orient3d. A point that is not strictly inside a tet (on a
// face, an edge, or a repeat of a vertex: with 52 random bits per coordinate, practically
// never) is dropped, and replacements are drawn from the same engine after all others, until
// `points` points are in. The same (points, seed) gives the same mesh on any platform.
#include <cstddef>
#include <cstdint>

#include "io/mesh_data.hpp"

namespace meshswap::gen {

/// Throws std::invalid_argument when 6 + 3 * points tets would not fit 32-bit face codes
/// (points > about 3.58e8).
io::MeshData random_cube(std::size_t points, std::uint64_t seed);

}  // namespace meshswap::gen
