#pragma once
// The flat-array mesh every function of quality/ reads:
//   xyz   = x, y, z of vertex 0, then of vertex 1, ... (2D: z = 0)
//   cells = dim + 1 vertex indices per cell, positively oriented (orient2d / orient3d > 0)
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace meshswap::quality {

/// Throws std::invalid_argument, naming the cell or value at fault, unless dim is 2 or 3,
/// xyz holds whole points, cells holds whole cells, and every cell has dim + 1 distinct
/// vertex indices below the vertex count. Orientation is not checked.
void check_flat_mesh(int dim, std::span<const double> xyz,
                     const std::vector<std::uint32_t>& cells);

/// The two halves of check_flat_mesh.
void check_coordinates(std::span<const double> xyz);
void check_cells(int dim, const std::vector<std::uint32_t>& cells, std::size_t vertex_count);

inline std::size_t vertex_count(std::span<const double> xyz) { return xyz.size() / 3; }

inline std::size_t cell_count(int dim, const std::vector<std::uint32_t>& cells) {
  return cells.size() / static_cast<std::size_t>(dim + 1);
}

}  // namespace meshswap::quality
