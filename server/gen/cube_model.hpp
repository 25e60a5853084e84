#pragma once
// The cube [-1,1]^3: its corners, its split into 6 tetrahedra, and its geometric model.
//
// Corner c (0..7): coordinate a (x = 0, y = 1, z = 2) is +1 if bit a of c is set, else -1.
//
//        6 ------- 7        model vertex (0, c+1): corner c
//       /|        /|        model edge   (1, 4a + r + 1): the edge along axis a whose two other
//      4 ------- 5 |                     coordinates are the bits of r (lower axis in bit 0)
//      | 2 ------|-3        model face   (2, 2a + s + 1): the face x_a = -1 (s = 0) or +1 (s = 1)
//      |/        |/         model region (3, 1)
//      0 ------- 1          z up, y into the page, x to the right
//
// The split is Kuhn's (Freudenthal's): one tet per permutation (a, b, c) of the axes,
// 0 -> 0 + e_a -> 0 + e_a + e_b -> 7, so all six share the diagonal 0-7, are congruent, and
// each cube face is cut by the diagonal through corner 0 or corner 7.
#include <array>
#include <cstdint>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::gen::cube {

constexpr int kCorners = 8;
constexpr int kEdges = 12;
constexpr int kFaces = 6;
constexpr io::ModelRef kRegion{3, 1};

/// 3 coordinates per corner, corners 0..7.
std::vector<double> corner_xyz();

/// The 6 Kuhn tets, 4 corner indices each, positively oriented.
std::vector<std::uint32_t> kuhn_tets();

/// The two corners of model edge e (0-based, tag e + 1), the one with the lower index first.
std::array<std::uint32_t, 2> edge_corners(int e);

/// The model face holding the triangle of three corners; the triangle must lie on one face.
io::ModelRef face_of(const std::array<std::uint32_t, 3>& corners);

/// Model vertices, edges, faces and the region, each with the tags of its boundary.
std::vector<io::ModelEntity> model();

/// The generated cubes' physical groups: "boundary" (2, 1: all six faces), "domain" (3, 1).
std::vector<io::PhysicalGroup> physicals();

/// Outward orientation of the face opposite vertex i of a positive tet (v0 v1 v2 v3): the
/// right-hand normal of (a, b, c) points away from vertex i (io/cell_facets.hpp's order).
inline constexpr std::array<std::array<unsigned, 3>, 4> kOutwardFace = {{
    {1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};

}  // namespace meshswap::gen::cube
