#pragma once
// The faces of a soup's tets as meshswap-mpi names them (mesh_soup, face_check, part_output):
// face i of a positively oriented tet is the one opposite vertex i, its vertices in io's
// order (io/cell_facets.hpp), so that its normal points out of the tet; its key is its
// vertices rising, the same from either side.
#include <array>
#include <cstddef>
#include <cstdint>

#include "io/cell_facets.hpp"
#include "support/vertex_tuple_order.hpp"

namespace meshswap::mpi {

using FaceKey = std::array<std::uint32_t, 3>;

inline FaceKey outward_face(const std::array<std::uint32_t, 4>& cell, int i) {
  const auto local = io::detail::local_facet(3, i);
  return {cell[static_cast<std::size_t>(local[0])], cell[static_cast<std::size_t>(local[1])],
          cell[static_cast<std::size_t>(local[2])]};
}

inline FaceKey face_key(const std::array<std::uint32_t, 4>& cell, int i) { return swap::rising<3>(outward_face(cell, i)); }

/// A key's hash, for hash maps and for the rank that checks a face.
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::uint64_t h = k[0] * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) + k[1] * 0xBF58476D1CE4E5B9ull;
    h ^= (h >> 31) + k[2] * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
};

}  // namespace meshswap::mpi
