#pragma once
// What a cavity replacement on dense arrays of cells and faces (the block pattern's LocalMesh,
// the parallel swap's TetPatch) does before it makes the new cells: the old cells' faces told
// apart, then the old cells taken off their faces.
//
//   a face between two old cells lies inside the cavity and goes (inner, listed once, from its
//   second cell); any other face of an old cell bounds it and stays (kept)
#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace meshswap::swap {

/// faces_of(c): the cell's faces (a range); sides_of(f): the face's two cells, none where
/// there is none, as an std::array<Cell, 2>&.
template <typename Cell, typename Face, typename FacesOf, typename SidesOf>
void split_cavity_faces(std::span<const Cell> old_cells, FacesOf faces_of, SidesOf sides_of, std::vector<Face>& kept,
                        std::vector<Face>& inner) {
  kept.clear();
  inner.clear();
  for (std::size_t k = 0; k < old_cells.size(); ++k) {
    for (Face f : faces_of(old_cells[k])) {
      const auto& side = sides_of(f);
      const Cell other = side[0] == old_cells[k] ? side[1] : side[0];
      const auto at = std::find(old_cells.begin(), old_cells.end(), other);
      if (at == old_cells.end()) {
        kept.push_back(f);
      } else if (static_cast<std::size_t>(at - old_cells.begin()) < k) {
        inner.push_back(f);
      }
    }
  }
}

/// Takes cell c off a face's sides: the other cell, if any, moves to side 0.
template <typename Cell>
void leave_face(std::array<Cell, 2>& side, Cell c, Cell none) {
  if (side[0] == c) side[0] = side[1];
  side[1] = none;
}

}  // namespace meshswap::swap
