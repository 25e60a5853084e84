#pragma once
// check_cgal_cavity: whether replacing a cavity of the C3T3's cells by new cells leaves a
// valid mesh, the test the cavity calls over CGAL (cgal_mesh_api_3.hpp) run before any of
// the cavity is applied. The rules are Mesh.replaceCavities' (idl/mesh.capnp), as
// db/cavity_check.hpp tests them on meshswap's database, here in CGAL's terms:
//   - the old cells are distinct cells of the complex and share one subdomain;
//   - every new cell is on four distinct vertices and positive by CGAL's exact orientation;
//   - a facet of two new cells is seen from both sides, and is inside the cavity or new;
//   - a facet of one new cell is a facet of the cavity's boundary seen from the same side,
//     or a new boundary facet (new, or inside the cavity) when a model face is given;
//   - a boundary facet of the cavity that no new cell has is on the mesh's boundary, on that
//     model face, with CGAL's infinite cell beyond it; new and replaced boundary facets come
//     together (a boundary reconfiguration) or not at all;
//   - the new cells' volume is the old cells' (to 1e-12 of the cavity's extent cubed, per cell).
#include <array>
#include <span>
#include <string>

#include "cgal_entities_3.hpp"

namespace meshswap::cgal {

/// Throws DbError(entity_creation_error) naming `where` and the broken rule.
void check_cgal_cavity(CgalEntities3& mesh, std::span<const CgalEntities3::Cell> old_cells,
                       std::span<const std::array<CgalEntities3::Vertex, 4>> new_cells,
                       const CgalEntities3::Model& new_boundary, const std::string& where);

}  // namespace meshswap::cgal
