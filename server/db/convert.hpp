#pragma once
// Moving a whole mesh between MeshData (files, generators) and the database.
#include "db/mesh_db.hpp"
#include "io/cell_facet_sort.hpp"
#include "io/mesh_data.hpp"

namespace meshswap::db {

/// Builds a database from data satisfying the invariants of io/mesh_data.hpp. Facets not
/// listed in the data are interior and classified on their cells' region. Each cell's facets
/// are matched by a sort of every cell facet (io::detail::cell_facets_by_key), not looked
/// up one by one, and no facet index is built (it lapses; the swap needs none, and the first
/// lookup by vertices rebuilds it).
MeshDb from_mesh_data(const io::MeshData& data);
/// The same database, its vertex coordinates taken over from data.xyz instead of copied (the
/// data's one copy of the points becomes the database's).
MeshDb from_mesh_data(io::MeshData&& data);
/// Either, given the sort of the cells' facets the read made of this data (io::read_mesh's
/// ReadHooks::sort), instead of sorting them again. Throws DbError if the sort is not of
/// this data's size.
MeshDb from_mesh_data(const io::MeshData& data, io::CellFacetSort sort);
MeshDb from_mesh_data(io::MeshData&& data, io::CellFacetSort sort);
/// The data's geometric model (entities by rising dimension, physical groups as read).
GeomModel model_of(const io::MeshData& data);

/// The live mesh as flat arrays: vertices and cells in slot order (renumbered densely), the
/// boundary, interface and model-face facets listed, the model and physical groups as read.
io::MeshData to_mesh_data(const MeshDb& db);
/// As to_mesh_data, but where no vertex slot is dead (after a swap, which deletes no vertex)
/// the points are the database's own, borrowed: valid while db lives and its vertices are
/// neither created nor destroyed. For reading the mesh where it stands (the table after a
/// swap), not for keeping it.
io::MeshData to_mesh_data_borrowing_points(const MeshDb& db);

}  // namespace meshswap::db
