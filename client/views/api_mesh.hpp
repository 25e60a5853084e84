#pragma once
// What a swap sees of a mesh through the IDL: the three interfaces, by reference to their
// Apis (bound to the database directly, to a generated Stub, or to a counting decorator).
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "geom.glue.hpp"
#include "mesh.glue.hpp"
#include "rel.glue.hpp"

namespace meshswap::views {

using Id = std::uint64_t;  // an IDL handle: entity, set, tag or model entity; 0 is none

/// The IDL's entity type of dimension d (0..3).
inline idl::EntityType type_of_dimension(int d) {
  constexpr idl::EntityType by_dim[] = {idl::EntityType::VERTEX, idl::EntityType::EDGE, idl::EntityType::FACE,
                                        idl::EntityType::REGION};
  return by_dim[d];
}

/// The cells' vertices one after the other.
template <typename T, std::size_t N>
std::vector<T> flat(std::span<const std::array<T, N>> cells) {
  std::vector<T> out;
  out.reserve(N * cells.size());
  for (const auto& c : cells) out.insert(out.end(), c.begin(), c.end());
  return out;
}

struct ApiMesh {
  idl::glue::MeshApi& mesh;
  idl::glue::ModelApi& model;
  idl::glue::RelationsApi& relations;
};

/// How the view talks to the interfaces. Both give the same answers in the same order, so
/// the same mesh comes out.
enum class CallPattern {
  single,  ///< the paper's: one entity per call; only facts that cannot change are remembered
  block,   ///< the whole mesh by block calls into a client-side copy; changes sent in batches
};

/// The entities a swap may touch: the facets of a set (0: the root set), and when a tag is
/// given, only those whose integer value of it is not 0. New entities join the scope.
struct Scope {
  Id set = 0;
  std::optional<Id> tag;
};

}  // namespace meshswap::views
