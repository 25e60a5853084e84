#pragma once
// Opaque 64-bit handles. A handle names one entity for as long as it lives; its slot may be
// reused after deletion, but with a new generation, so a stale handle is detected, never
// mistaken for the new occupant.
//
//   bit 63..61   60..32            31..0
//   [ kind:3 ] [ generation:29 ] [ slot index:32 ]
//
// Generations start at 1, so the value 0 is never a live handle (the null handle). After 2^29
// reuses of one slot its generation wraps back to 1.
#include <cstdint>
#include <functional>

namespace meshswap::db {

/// iBase entity types (the entity's topological dimension), plus entity sets.
enum class EntityType : std::uint8_t { vertex = 0, edge = 1, face = 2, region = 3, set = 4 };

/// iMesh topologies this database stores.
enum class Topology : std::uint8_t { point = 0, line_segment = 1, triangle = 2, tetrahedron = 5 };

inline constexpr int type_dimension(EntityType t) { return static_cast<int>(t); }
inline constexpr EntityType type_of_dimension(int d) { return static_cast<EntityType>(d); }

/// Topology of the simplex of dimension d.
inline constexpr Topology simplex_topology(int d) {
  constexpr Topology by_dim[] = {Topology::point, Topology::line_segment, Topology::triangle,
                                 Topology::tetrahedron};
  return by_dim[d];
}

struct Handle {
  std::uint64_t value = 0;

  static constexpr std::uint32_t kGenerationBits = 29;
  static constexpr std::uint32_t kGenerationMask = (1u << kGenerationBits) - 1;

  static constexpr Handle make(EntityType kind, std::uint32_t generation, std::uint32_t index) {
    return {(std::uint64_t{static_cast<std::uint8_t>(kind)} << 61) |
            (std::uint64_t{generation & kGenerationMask} << 32) | index};
  }
  constexpr EntityType kind() const { return static_cast<EntityType>(value >> 61); }
  constexpr std::uint32_t generation() const {
    return static_cast<std::uint32_t>(value >> 32) & kGenerationMask;
  }
  constexpr std::uint32_t index() const { return static_cast<std::uint32_t>(value); }
  constexpr bool is_null() const { return value == 0; }

  friend constexpr bool operator==(Handle, Handle) = default;
  friend constexpr auto operator<=>(Handle, Handle) = default;
};

/// Outcome of a create call (iBase creation status).
enum class CreationStatus : std::uint8_t { created_new = 0, already_existed = 1 };

}  // namespace meshswap::db

/// Handles as hash keys (the swap kernels keep per-cell data in hash maps).
template <>
struct std::hash<meshswap::db::Handle> {
  std::size_t operator()(meshswap::db::Handle h) const noexcept { return std::hash<std::uint64_t>{}(h.value); }
};
