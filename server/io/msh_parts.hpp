#pragma once
// A partitioned .msh 4.1 mesh: one file per part, as gmsh writes it with
// Mesh.PartitionSplitMeshFiles = 1 (`gmsh in.msh -part N -part_split -save_all -o NAME.msh`
// writes NAME_1.msh ... NAME_N.msh). Each part file holds the whole model's $Entities, then
// $PartitionedEntities: the part's pieces of the model entities, each naming its parent (the
// model entity it is a piece of) and the parts it lies in, and the part's nodes and elements
// on those pieces. Node and element tags are the whole mesh's, so a node on the seam between
// parts is in each of their files, under the same tag.
//
//   $PartitionedEntities
//   parts                               (how many the whole mesh has)
//   0                                   (ghost entities: none written, any read and ignored)
//   points curves surfaces volumes
//   tag parentDim parentTag 1 part  bbox  physicals  [bounding: 0]      (one line each)
//   $EndPartitionedEntities
//
// gmsh also makes entities for the seams between parts (a surface whose parent is a volume,
// a curve whose parent is a surface or a volume, ...) and lists elements on them: those are
// not part of the mesh's classification, and reading drops them.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::io {

namespace detail {
class OutputFile;
}

/// The file of part `part` (1, 2, ...) of the mesh saved as `whole`: NAME.msh -> NAME_part.msh.
std::filesystem::path part_file(const std::filesystem::path& whole, std::size_t part);

/// Elements of one dimension from a part file: tags, dim+1 node tags each, and classes.
struct PartElements {
  std::vector<std::size_t> tags;
  std::vector<std::size_t> nodes;
  std::vector<ModelRef> classes;
};

/// One part file's content, named by the whole mesh's model: each node and element on a piece
/// of a model entity is classified on that entity; the seams' elements are dropped.
struct MshPart {
  std::size_t parts = 0;                 ///< how many parts the whole mesh has
  std::vector<std::size_t> node_tags;    ///< each once
  std::vector<double> xyz;               ///< 3 per node
  std::vector<ModelRef> node_class;      ///< one per node: its piece's parent
  PartElements cells;                    ///< tetrahedra (3D) or triangles (2D)
  PartElements facets;                   ///< triangles on model faces (3D), lines on model curves (2D)
  std::vector<PartElements> lower;       ///< by dimension 0 .. dim - 2 (points, 3D lines)
  std::vector<ModelEntity> model;        ///< the whole model, by (dim, tag)
  std::vector<PhysicalGroup> physicals;  ///< the model's groups (of model entities only), by (dim, tag)
};

/// Reads one part file (gmsh reads it, after the structure check every .msh gets). Throws
/// MeshFileError naming the file: not a partitioned .msh 4.1 file (no $PartitionedEntities),
/// an element of another type than points, lines, triangles and tetrahedra, a node or
/// element on an entity that is neither a model entity nor a piece of one. Cells and their
/// orientation are not checked here: only the whole mesh can be (meshswap-mpi does).
MshPart read_msh_part(const std::filesystem::path& file);

/// How one part's numbers fit into the whole mesh's: every node's and element's tag.
struct PartNumbering {
  std::size_t part = 1, parts = 1;                  ///< this part, 1-based, of `parts`
  std::vector<std::size_t> node_tags;               ///< one per vertex of the part's MeshData
  std::vector<std::size_t> cell_tags, facet_tags;   ///< one per cell, one per facet
  std::vector<std::vector<std::size_t>> lower_tags; ///< one per element of each of `lower`
};

/// A file written beside its target under a temporary name, not yet in place: commit()
/// renames it there; destroyed uncommitted, it removes the temporary. The parts of a mesh are
/// all written first and then committed, so that a run that fails leaves none half-written.
class StagedMeshFile {
 public:
  explicit StagedMeshFile(std::unique_ptr<detail::OutputFile> file);
  ~StagedMeshFile();
  StagedMeshFile(StagedMeshFile&&) noexcept;
  StagedMeshFile& operator=(StagedMeshFile&&) noexcept;
  void commit();

 private:
  std::unique_ptr<detail::OutputFile> file_;
};

/// Writes `mesh` as one part file of a partitioned .msh 4.1 mesh (ASCII, exact coordinates):
/// `mesh` holds the part's vertices, its cells, the facets and lower elements it writes, and
/// the whole model and physical groups. Each model entity the part has a node or an element
/// on gets one piece, tagged past the model's own tags of its dimension so that no two parts'
/// pieces share a tag (piece of the k-th entity of dimension d in part p: max tag of d +
/// k * parts + p). The file is finished but not in place until commit(). `mesh` is not
/// validated (a part alone is not a valid mesh: its seams are unlisted boundaries).
StagedMeshFile stage_msh_part(const MeshData& mesh, const PartNumbering& numbering, const std::filesystem::path& file);

}  // namespace meshswap::io
