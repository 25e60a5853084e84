#pragma once
// NativeScope: what the native swap views of both dimensions share — the scope (a set of the
// mesh, the root set for the whole mesh, and optionally an integer tag) and the replacement
// of a cavity of cells by new cells.
//
// A facet is in scope when it is in the set and, with a tag, carries a non-zero value of it.
// Cells and facets a replacement creates join the set, and new facets get the tag value 1.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "db/mesh_db.hpp"
#include "support/huge_pages.hpp"

namespace meshswap::db {

class NativeScope {
 public:
  NativeScope(MeshDb& db, Handle set, std::optional<TagId> tag);

  /// The in-scope facets: slot order for the whole mesh, member order for a user set.
  swap::LargeVector<Handle> facets_in_scope();
  bool in_scope(Handle facet) const;

  /// Deletes old_cells and the facets inside the cavity (named by two old cells), creates
  /// the new cells (vertex slots, positively oriented) on the old cells' region. New facets
  /// are classified on that region, except those left with one cell (a new boundary facet,
  /// from a boundary reconfiguration), which go on new_boundary. Returns the new cells.
  /// Unchecked (the native views, and Mesh.replaceCavities after server/db/cavity_check.hpp
  /// accepted the cavity): the new cells' facets are looked for only among the cavity's
  /// kept facets and the ones the new cells make, so a cavity must touch no facet outside.
  std::vector<Handle> replace_cavity(std::span<const Handle> old_cells,
                                     std::span<const std::array<std::uint32_t, 4>> new_cells,
                                     ModelIndex new_boundary);
  /// replace_cavity, the new cells appended to `made` (for a caller that keeps one list).
  void replace_cavity(std::span<const Handle> old_cells, std::span<const std::array<std::uint32_t, 4>> new_cells,
                      ModelIndex new_boundary, std::vector<Handle>& made);

 protected:
  MeshDb& db_;

 private:
  void join_scope(Handle entity, bool is_facet);

  // replace_cavity's working lists, kept between calls so that a swap allocates nothing but
  // its answer (or nothing); cleared at the start of each call.
  struct CavityScratch {
    std::vector<std::uint32_t> kept, inner, created;
    MeshDb::NearbyFacets nearby;
  };

  CavityScratch scratch_;
  Handle set_;
  bool whole_mesh_;
  std::optional<TagId> tag_;
};

}  // namespace meshswap::db
