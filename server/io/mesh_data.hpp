#pragma once
// MeshData: a mesh as flat arrays, the exchange format between mesh files and the database.
// Readers produce it, writers consume it, the database is built from it and dumps to it.
// It knows nothing of files or of the database.
//
// Invariants of a MeshData that a reader returns (checked by validate_mesh_data):
//   - dim is 2 (triangles in the plane z = 0) or 3 (tetrahedra);
//   - xyz holds 3 finite coordinates per vertex; vertex_class has one entry per vertex;
//   - cells holds dim+1 vertex indices per cell, each < vertex_count(), the cell positively
//     oriented (counter-clockwise triangles, tets with positive signed volume), none flat,
//     no two cells on the same vertex set; cell_class has one entry per cell, on a model
//     entity of dimension dim;
//   - facets lists the boundary and interface facets (dim vertex indices each, the 2D edges or
//     the 3D triangles) with one facet_class entry each, on a model entity of dimension dim-1;
//     every facet on exactly one cell, or on two cells of different regions, is listed;
//     no facet is on more than two cells;
//   - lower holds the elements of dimension below dim-1 (3D lines on model curves, points on
//     model vertices), kept only so that they survive a round trip;
//   - every ModelRef names an entry of model.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "support/coordinates.hpp"

namespace meshswap::io {

/// A geometric model entity, named as gmsh names it: (dimension, tag).
struct ModelRef {
  int dim = 0;
  int tag = 0;
  friend bool operator==(const ModelRef&, const ModelRef&) = default;
  friend auto operator<=>(const ModelRef&, const ModelRef&) = default;
};

/// One entity of the geometric model the mesh is classified on.
struct ModelEntity {
  ModelRef ref;
  std::string name;                 ///< may be empty
  std::vector<int> boundary_tags;   ///< tags of the entities of dimension ref.dim-1 bounding it
  /// Made by our inference (infer_boundary_classification) for a file that listed no facets,
  /// not read from a file: a .msh 4.1 writer may leave its elements out (write_msh.cpp).
  bool inferred = false;
};

/// A physical group: a named union of model entities of one dimension (survives round trips).
struct PhysicalGroup {
  int dim = 0;
  int tag = 0;
  std::string name;                 ///< may be empty
  std::vector<int> entity_tags;
};

/// Elements of one dimension below the facets, kept for round trips (lines, points).
struct LowerElements {
  int dim = 0;                      ///< 0 (points) or 1 (lines, in 3D only)
  std::vector<std::uint32_t> vertices;  ///< dim+1 per element
  std::vector<ModelRef> classes;        ///< one per element
};

struct MeshData {
  int dim = 0;
  /// x,y,z per vertex; on huge pages once large, or borrowed from a caller's array (the
  /// Python module's), and taken over, not copied, by a database built from an rvalue
  /// (db::from_mesh_data).
  swap::Coordinates xyz;
  std::vector<ModelRef> vertex_class;       ///< one per vertex
  std::vector<std::uint32_t> cells;         ///< dim+1 per cell
  std::vector<ModelRef> cell_class;         ///< one per cell
  std::vector<std::uint32_t> facets;        ///< dim per boundary/interface facet
  std::vector<ModelRef> facet_class;        ///< one per listed facet
  std::vector<LowerElements> lower;
  std::vector<ModelEntity> model;
  std::vector<PhysicalGroup> physicals;

  std::size_t vertex_count() const { return xyz.size() / 3; }
  std::size_t cell_count() const { return dim ? cells.size() / static_cast<std::size_t>(dim + 1) : 0; }
  std::size_t facet_count() const { return dim ? facets.size() / static_cast<std::size_t>(dim) : 0; }
};

}  // namespace meshswap::io
