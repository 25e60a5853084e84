#pragma once
// Facets listed more than once, as CGAL's Mesh_3 writes a Medit file (internal to io/).
//
// CGAL's output_to_medit (its default, show_patches = false) writes every surface facet
// twice, once in each orientation, with the subdomain index of one side as the reference
// (the smaller first; the outside, 0, takes the other side's index):
//
//      region 1 | region 2            boundary of region 1       interface of regions 1 and 2
//   ------------+-----------          (a b c) ref 1              (a b c) ref 1
//               |                     (c b a) ref 1              (c b a) ref 2
//
// merge_facet_copies reads such a file as one facet per triangle:
//   - copies with the same reference (either orientation): one facet on that model face;
//   - two different references {p, q} on a facet between two cells of different regions:
//     the pair names the interface: one facet on a model face of its own, one new model face
//     per pair, tagged after the file's largest face tag in order of (p, q);
//   - anything else (different references on a boundary facet or inside one region, three
//     or more references) is a MeshFileError naming the facet and its references.
// The first copy's vertex order is kept. A vertex classified on a model face that no longer
// touches it (it lay only on facets moved to an interface's face) moves to the face of the
// first listed facet through it.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "io/cell_facets.hpp"
#include "io/mesh_data.hpp"

namespace meshswap::io::detail {

struct FacetCopies {
  std::size_t dropped = 0;        ///< listed facets that were copies of another
  std::size_t interface_faces = 0;  ///< model faces made for pairs of references
};

/// `cell_facets` is cell_facets_by_key(mesh); the cells must be valid (check_cell_structure).
FacetCopies merge_facet_copies(MeshData& mesh, const CellFacets& cell_facets,
                               const std::filesystem::path& file);

}  // namespace meshswap::io::detail
