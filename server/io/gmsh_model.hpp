#pragma once
// What gmsh read from a file, copied out of gmsh's global state (internal to io/).
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "io/file_access.hpp"
#include "io/mesh_data.hpp"
#include "support/huge_pages.hpp"

namespace meshswap::io::detail {

/// The elements of one type on one model entity.
struct GmshBlock {
  int type = 0;
  ModelRef entity;
  swap::LargeVector<std::size_t> tags;
  swap::LargeVector<std::size_t> nodes;  ///< nodes per element x tags.size()
};

/// The large arrays on huge pages (a 10^7-tet file's model is ~0.5 GB).
struct GmshModel {
  swap::LargeVector<std::size_t> node_tags;
  swap::LargeVector<double> coords;          ///< 3 per node
  swap::LargeVector<ModelRef> node_entity;   ///< the entity each node is classified on
  std::vector<GmshBlock> blocks;
  std::vector<ModelEntity> entities;   ///< with names and (unoriented) boundaries
  std::vector<PhysicalGroup> physicals;
  std::map<int, std::string> type_names;
  /// A partitioned mesh's entities (gmsh's "partitioned entities") -> the model entity each
  /// is a piece of; the model's own entities are not keys.
  std::map<ModelRef, ModelRef> parents;
};

/// Opens `file` with gmsh and copies its model out; MeshFileError with gmsh's logged reason
/// if gmsh fails or cannot be loaded. Holds a GmshSession and clears gmsh's models before
/// and after.
GmshModel load_with_gmsh(const std::filesystem::path& file);

/// gmsh's node count for an element type (0 if unknown): from element_types.hpp for the
/// types it lists, else from gmsh (loaded then, holding a GmshSession for the call).
int gmsh_nodes_per_type(int type);

/// The MeshData the model describes, before any check beyond element types and node
/// references. A .vtk file's lower-dimensional elements carry no classification and are dropped.
MeshData to_mesh_data(const GmshModel& model, FileFormat format, const std::filesystem::path& file);

}  // namespace meshswap::io::detail
