#pragma once
// The facets of a simplicial mesh as seen from its cells (internal to io/).
//
//   3D: facet i of a tet is the triangle opposite vertex i, ordered so that its normal
//       (right-hand rule) points out of the tet:      2D: edge i is opposite vertex i, ordered
//            3                                          so the triangle lies on its left:
//           /|\        face 0 = (1 2 3)                        2
//          / | \       face 1 = (0 3 2)                       / \      edge 0 = (1 2)
//         0--|--2      face 2 = (0 1 3)                      /   \     edge 1 = (2 0)
//          \ | /       face 3 = (0 2 1)                     0-----1    edge 2 = (0 1)
//            1
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "io/key_runs.hpp"

#include "io/mesh_data.hpp"
#include "support/huge_pages.hpp"

namespace meshswap::io::detail {

/// Vertex indices of a facet, sorted increasingly; unused slots (2D) hold kNoVertex.
using FacetKey = std::array<std::uint32_t, 3>;
inline constexpr std::uint32_t kNoVertex = UINT32_MAX;

FacetKey facet_key(std::span<const std::uint32_t> facet_vertices);
/// "(a b c)" (2D: "(a b)") for messages.
std::string describe_key(const FacetKey& key, int dim);

/// Position of the local facet's vertices within its cell (dim 2 or 3).
std::span<const int> local_facet(int dim, int facet);

/// The vertices of facet `facet` of cell `cell`, in outward order (dim of them).
std::array<std::uint32_t, 3> cell_facet_vertices(const MeshData& mesh, std::size_t cell, int facet);

/// A cell's facet and its key, in 16 bytes: the cell and its local facet share a word.
struct CellFacet {
  FacetKey key;
  std::uint32_t cell_and_local;  ///< cell << 2 | local

  static CellFacet of(const FacetKey& key, std::uint32_t cell, int local) {
    return {key, cell << 2 | static_cast<std::uint32_t>(local)};
  }
  std::uint32_t cell() const { return cell_and_local >> 2; }
  int local() const { return static_cast<int>(cell_and_local & 3u); }
};
static_assert(sizeof(CellFacet) == 16);
/// The cells a mesh may have: a cell's number takes 30 bits of CellFacet (check_shape refuses more).
inline constexpr std::size_t kMaxCells = (std::size_t{1} << 30) - 1;
/// On huge pages once large: (dim+1) entries per cell, 0.64 GB at 10^7 tets.
using CellFacets = swap::LargeVector<CellFacet>;

/// A facet the mesh lists (MeshData::facets), by its key.
struct ListedFacet {
  FacetKey key;
  std::size_t facet;  ///< its position in MeshData::facets
};

/// Every listed facet, sorted by key then position: copies of one facet are adjacent.
std::vector<ListedFacet> listed_facets_by_key(const MeshData& mesh);

/// Every (cell, local facet), sorted by key then cell: the cells of one facet are adjacent.
/// Requires valid vertex indices (a key whose smallest vertex is past the last throws
/// std::out_of_range: a caller's bug).
CellFacets cell_facets_by_key(const MeshData& mesh);


}  // namespace meshswap::io::detail
