#pragma once
// A tetrahedral MeshData (io/mesh_data.hpp) as the distributed swap's soup, and back: each
// rank cuts its cells loose as its part of the soup, and after the swap rank 0 puts the cells
// every rank gathered back into the mesh to write.
//
//   soup model m   = models[m]: the regions and the model faces the mesh's cells and facets
//                    are classified on (model_dims: 3 or 2)
//   soup vertex v  = the mesh's vertex v (its place in the file: the kernel's order)
//   cell face i    = opposite vertex i: its listed facet's model face, else the cell's region
#include <array>
#include <vector>

#include "cell_record.hpp"
#include "io/mesh_data.hpp"
#include "parallel/tet_soup.hpp"

namespace meshswap::mpi {

/// The soup's model numbers: the model faces and regions of `rest`'s model, in its order (so
/// the same on every rank that holds the rest).
std::vector<io::ModelRef> soup_models(const io::MeshData& rest);

/// Some of a mesh's cells as a soup (without coordinates: the caller sets them): `cells` (4
/// vertices each, `rest`'s numbers, positively oriented), `classes` their regions, `ids`
/// their names (null: 0, 1, 2 ...); each face's model is its listed facet's in `rest`, else
/// the cell's region.
swap::TetSoup soup_of_cells(const io::MeshData& rest, const std::vector<std::uint32_t>& cells,
                            const std::vector<io::ModelRef>& classes, const std::vector<std::uint64_t>* ids,
                            const std::vector<io::ModelRef>& models);

/// `mesh` (a mesh without its cells) with `cells` as its cells, in the rising order of their
/// vertex tuples (the same file for the same cells, however they were gathered), and its
/// facets read from the cells' face models: the ones it listed that are still there, in its
/// order and vertex order, then the new ones, each once, as its first cell's face (outward).
io::MeshData mesh_with_cells(io::MeshData mesh, std::vector<CellRecord> cells, const std::vector<io::ModelRef>& models);

}  // namespace meshswap::mpi
