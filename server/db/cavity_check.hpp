#pragma once
// check_cavity: whether replacing a cavity of cells by new cells leaves a valid mesh — the
// test Mesh.replaceCavities (idl/mesh.capnp) runs before it changes anything, so that a
// client's swap is applied whole or not at all and never inverts or overlaps a cell.
//
// Accepted when, with the cavity's "kept" facets those named by one old cell and its
// "inner" facets those named by two:
//   - the old cells are distinct and share one region;
//   - every new cell is positively oriented and on distinct vertices;
//   - a facet named by two new cells is named from opposite sides and is new or inner;
//   - a facet named by one new cell is a kept facet, seen from the same side as by its old
//     cell, or a new boundary facet (not in the mesh, or inner) on model face new_boundary;
//   - a kept facet no new cell names is a mesh-boundary facet on model face new_boundary
//     (boundary reconfigurations only, and both ways at once);
//   - the new cells' volume (area) is the old cells' (relative 1e-10).
// A plain 2D edge flip (is_plain_edge_flip) meets all of these by its shape and two
// orientation tests, and is accepted on those alone: the most common cavity of a 2D swap.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "db/mesh_db.hpp"

namespace meshswap::db {

/// Whether a 2D cavity is two cells of one region on an edge (p q) becoming the two cells on
/// the other diagonal (r s) of their quadrilateral, both strictly positive (so the
/// quadrilateral is strictly convex), in a mesh with no facet on no cell:
///
///            q                 q
///          / | \             /   \   new: (r p s), (s q r)
///         r  |  s    ->      r --- s
///          \ | /             \   /     old: (r p q), (s q p)
///            p                 p
///
/// (counter-clockwise; the new cells in any rotation and order).
/// Such a cavity passes every test of the check (the new cells cover the same quadrilateral
/// and keep its four sides, seen from inside; the new facet r-s lies inside it), which is
/// what makes it the check's shortcut.
bool is_plain_edge_flip(const MeshDb& db, std::span<const std::uint32_t> old_cells,
                        std::span<const std::array<std::uint32_t, 4>> new_cells);

/// Checks cavities one after another, its work arrays kept from one to the next.
class CavityChecker {
 public:
  CavityChecker();
  ~CavityChecker();
  CavityChecker(const CavityChecker&) = delete;
  CavityChecker& operator=(const CavityChecker&) = delete;

  /// Throws DbError(entity_creation_error) naming `call`, the cavity's number and the reason.
  /// old_cells: live cell slots; new_cells: live vertex slots (dim + 1 used each).
  void check(const MeshDb& db, std::span<const std::uint32_t> old_cells,
             std::span<const std::array<std::uint32_t, 4>> new_cells, ModelIndex new_boundary, const char* call,
             std::size_t cavity);
  /// check() without the edge flip's shortcut: every test, for every cavity.
  void check_in_full(const MeshDb& db, std::span<const std::uint32_t> old_cells,
                     std::span<const std::array<std::uint32_t, 4>> new_cells, ModelIndex new_boundary,
                     const char* call, std::size_t cavity);

  struct Named;  // a facet of the cavity as one of its cells names it
  /// Kept from one cavity to the next: the facets the old and the new cells name, each list
  /// with its index's table, and the new facets that may need a look in the mesh.
  struct WorkArrays {
    std::vector<Named> olds, news;
    std::vector<std::uint32_t> old_table, new_table;
    std::vector<const Named*> unsure;
  };

 private:
  WorkArrays work_;
};

}  // namespace meshswap::db
