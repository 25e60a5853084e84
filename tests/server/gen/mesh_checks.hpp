#pragma once
// Checks of MeshData facts that hold for any generated mesh, computed from the arrays alone.
#include <array>
#include <cstdint>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::gen::test {

/// Every ModelRef (vertex, cell, facet, lower element classes, boundary tags, physicals)
/// names an entity of `model` of the right dimension; counts match the arrays.
void expect_consistent(const io::MeshData& mesh);

/// The cells' facets (dim vertices each, sorted) that lie on exactly one cell, sorted; fails
/// the test if a facet lies on more than two cells.
std::vector<std::vector<std::uint32_t>> facets_on_one_cell(const io::MeshData& mesh);

/// The listed facets, each sorted, the list sorted.
std::vector<std::vector<std::uint32_t>> listed_facets(const io::MeshData& mesh);

/// Signed volume (3D) or area (2D) of cell c, computed in long double.
long double cell_measure(const io::MeshData& mesh, std::size_t c);

/// Exact orientation sign of cell c (orient3d or orient2d).
int cell_orientation(const io::MeshData& mesh, std::size_t c);

const double* point(const io::MeshData& mesh, std::uint32_t v);

/// Every cell strictly positive (exact), and their measures summing to `total` (relative
/// tolerance 1e-12): a mesh of the domain without inverted cells or gaps of volume.
void expect_positive_cells_filling(const io::MeshData& mesh, double total);

/// The side of the cube [-1,1]^3 that holds the triangle: the plane x_a = s (a in 0..2,
/// s = -1 or +1) as 2 a + (s + 1) / 2; -1 if none does.
int cube_face_plane(const io::MeshData& mesh, const std::uint32_t* tri);

/// The listed facets of a mesh of the cube [-1,1]^3: each on a side, facing outwards, each
/// side on one model face of its own, and the facets of a side covering its area 4 (to
/// within area_tolerance).
void expect_facets_tile_cube_faces(const io::MeshData& mesh, double area_tolerance);

}  // namespace meshswap::gen::test
