#pragma once
// CavityLists: the lists Mesh.replaceCavities and Mesh.streamCavities take (idl/mesh.capnp),
// and the check of their shapes that every database makes before it reads a cavity of them.
#include <cstddef>
#include <cstdint>
#include <span>

namespace meshswap::api {

struct CavityLists {
  std::span<const std::uint64_t> oldCells;
  std::span<const std::uint32_t> oldMade;
  std::span<const std::int32_t> oldOffsets;
  std::span<const std::uint64_t> newVertices;
  std::span<const std::int32_t> newOffsets;
  std::span<const std::uint64_t> newBoundaries;
};

/// The number of cavities (newBoundaries' length), once the lists fit together: oldMade as
/// long as oldCells, newVertices `per` (dim + 1) per new cell, and each offsets list one entry
/// longer than newBoundaries, from 0 to its list's end, giving every cavity an entry. A
/// DbError(bad_array_size) naming `call` otherwise.
std::size_t check_cavity_lists(const CavityLists& in, std::size_t per, const char* call);

}  // namespace meshswap::api
