#pragma once
// CellFacetSort: every cell facet of a checked mesh, sorted by its vertices (cell_facets_by_key,
// which the read's facet checks make anyway), handed on to the database build: it matches
// each cell's facets by walking the sort instead of looking each one up.
//
// Invariant: by_key is cell_facets_by_key(mesh) of the mesh it was returned with, whose cells
// have not changed since (the database build checks the size, not the content).
#include "io/cell_facets.hpp"

namespace meshswap::io {

struct CellFacetSort {
  detail::CellFacets by_key;  ///< (dim+1) per cell: the cells of one facet adjacent
};

}  // namespace meshswap::io
