#pragma once
// The VTK cell types a reader of ours knows (internal to io/), for the legacy .vtk reader and
// the .vtu reader alike: how many points each needs, and the one rule both hold a cell to.
#include <cstdint>
#include <string>

namespace meshswap::io::detail {

/// The most points a cell may have (the largest fixed-size type: a 20-node hexahedron).
inline constexpr std::int64_t kMaxVtkCellPoints = 20;

/// Points of the VTK cell types of fixed size (vertex, line, triangle, pixel, quad, tetra,
/// voxel, hexahedron, wedge, pyramid, and the quadratic edge/triangle/quad/tetra/hexahedron);
/// 0 for the others (poly-vertex, poly-line, strip, polygon: any size) and unknown types.
int vtk_points_of_type(std::int64_t type);

/// Poly-vertex, poly-line, triangle strip, polygon: any number of points.
bool is_variable_size_vtk_type(std::int64_t type);

/// Why cell `cell` of VTK type `type` with `points` points cannot be read: an unknown type,
/// a fixed-size type with another number of points, or a variable-size one outside 1 to
/// kMaxVtkCellPoints; empty if it can.
std::string vtk_cell_problem(std::int64_t cell, std::int64_t type, std::int64_t points);

}  // namespace meshswap::io::detail
