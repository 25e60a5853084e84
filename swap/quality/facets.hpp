#pragma once
// The interior facets of a flat cell list (see flat_mesh.hpp), matched by sorting: no
// database, no adjacency structure, no map per facet.
//
// Facet i of cell c is the facet opposite the cell's local vertex i (all the cell's
// vertices but that one). Its id is c * (dim + 1) + i, which is also the index in `cells`
// of that opposite vertex:
//
//     cells:  ... | v0 v1 v2 v3 | ...        facet id c*4+2 = {v0, v1, v3}, opposite v2
//                  ^ c*4
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace meshswap::quality {

using FacetId = std::uint32_t;

/// One facet shared by two cells, named from each side; side[0] < side[1].
struct InteriorFacet {
  FacetId side[2];
};

/// Every facet shared by two cells, once, ordered by its sorted vertex list; boundary
/// facets (one cell) are left out. Time O(facets) but for sorting the few facets that
/// share a smallest vertex; scratch memory 4 bytes per facet. Throws std::invalid_argument
/// for cells that check_cells rejects, for a facet in three or more cells (a non-manifold
/// mesh), or for a mesh of 2^32 facets or more.
std::vector<InteriorFacet> interior_facets(int dim, std::size_t vertex_count,
                                           const std::vector<std::uint32_t>& cells);

/// The same facets in the same order, handed to `visit` one by one instead of stored.
using InteriorFacetVisitor = std::function<void(const InteriorFacet&)>;
void for_each_interior_facet(int dim, std::size_t vertex_count,
                             const std::vector<std::uint32_t>& cells,
                             const InteriorFacetVisitor& visit);

}  // namespace meshswap::quality
