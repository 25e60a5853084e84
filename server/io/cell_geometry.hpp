#pragma once
// Exact orientation of a cell (internal to io/).
#include <cstddef>

#include "io/mesh_data.hpp"

namespace meshswap::io::detail {

/// +1 positive (counter-clockwise triangle, tet of positive volume), -1 inverted, 0 flat.
/// Requires valid indices and finite coordinates.
int cell_orientation(const MeshData& mesh, std::size_t cell);

/// Swaps the cell's last two vertices, which inverts it.
void flip_cell(MeshData& mesh, std::size_t cell);

}  // namespace meshswap::io::detail
