#pragma once
// The IDL's handles on a mesh in CGAL's database (cgal_entities_2.hpp, cgal_entities_3.hpp):
// opaque 64-bit values, kind in the top byte, a number + 1 below (never 0). A handle never
// names another entity once its own is gone.
#include <cstdint>

namespace meshswap::cgal {

using Id = std::uint64_t;

enum class Kind : std::uint8_t { none = 0, vertex = 1, facet = 2, cell = 3, set = 4, iterator = 5, stream = 6 };

constexpr Id tagged(Kind k, std::uint64_t number) { return (Id{static_cast<std::uint8_t>(k)} << 56) | (number + 1); }
constexpr Kind kind_of(Id h) { return static_cast<Kind>(h >> 56); }
/// The number a handle of its kind carries (garbage for 0).
constexpr std::uint64_t number_of(Id h) { return (h & ((Id{1} << 56) - 1)) - 1; }

/// The root set, the only entity set of CGAL's database.
inline constexpr Id kRootSet = tagged(Kind::set, 0);

/// Throws DbError(invalid_entity_handle) naming the call: no live `what` with handle h.
[[noreturn]] void no_such(const char* what, Id h, const char* call);

}  // namespace meshswap::cgal
