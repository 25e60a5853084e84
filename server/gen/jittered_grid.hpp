#pragma once
// jittered_grid_cube: a random tetrahedral mesh of the cube [-1,1]^3 whose poorness does not
// grow with its size, for measuring how the swap itself scales (random_cube's meshes need more
// swaps per tet the larger they are). The cube is divided into k x k x k small cubes of side
// h = 2/k, each split into Kuhn's 6 tets exactly as cube::kuhn_tets() splits the cube (same
// corner numbering, translated and scaled: see cube_model.hpp). Kuhn's split is translation
// invariant, every square cut by the diagonal of the same direction, so neighbouring small
// cubes share their faces' triangles and the mesh is conforming. Then every vertex strictly
// inside the cube is moved randomly (the jitter, below). So:
//
//   k      = max(1, round(cbrt(points)) - 1): (k + 1)^3 vertices, about `points`;
//   cells  = 6 k^3, all positive, one region (3, 1), in small-cube order, 6 per small cube;
//   vertices = grid point (i, j, l), 0 <= i, j, l <= k, at index i + (k+1) (j + (k+1) l)
//     (x fastest, then y, then z), each on the lowest-dimensional model entity holding it:
//     the 8 corners on model vertices (0, c+1), the others on the cube's edges on model edges
//     (1, ...), on its faces on model faces (2, ...), inside on the region (3, 1);
//   facets = the 12 k^2 triangles of the cube's faces, oriented outwards, on model faces
//     (2, 1..6), face by face in tag order;
//   lower  = the 8 corners as points, then the 12 cube edges as k lines each on model edges
//     (1, 1..12), each edge from its lower corner up;
//   model, physicals = as random_cube's (cube::model(); "boundary" (2, 1), "domain" (3, 1)).
//
//      6 --- 7 --- 8        the layer z = -1 of the grid points for k = 2 (vertex indices);
//      |     |     |        the layer above starts at 9, the top one (z = +1) at 18.
//      3 --- 4 --- 5        Small cube q has its corner 0 at grid point q; its corner c
//      |     |     |        (cube_model.hpp: bit a of c set = the upper end along axis a)
//      0 --- 1 --- 2        at q + (bits of c). y up, x to the right.
//
// The jitter: std::mt19937_64(seed), three draws (x, y, z) per interior vertex in vertex
// order, each converted exactly by coordinate_from_bits (random_points.hpp) to u in (-1, 1):
// the displacement is u * 0.4 h per coordinate. Boundary vertices draw nothing and never move,
// so boundary facets stay flat on their model faces. A displacement is kept only if every tet
// around the vertex stays strictly positive (exact orient3d), else halved and tried again, at
// most 4 times, else the vertex stays where it is. Every step is a correctly rounded IEEE
// operation (and k is computed in integers), so the same (points, seed) gives the same mesh
// on any platform.
#include <cstddef>
#include <cstdint>

#include "io/mesh_data.hpp"

namespace meshswap::gen {

/// Throws std::invalid_argument when the 6 k^3 tets would not fit 32-bit face codes 4t + i
/// (k > 563, points above about 1.8e8).
io::MeshData jittered_grid_cube(std::size_t points, std::uint64_t seed);

}  // namespace meshswap::gen
