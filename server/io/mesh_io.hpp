#pragma once
// Mesh files <-> MeshData. Reading goes through gmsh (.msh 2.2/4.1 ASCII or binary, Medit
// .mesh) or our own readers (legacy .vtk 2.0-5.1, vtk_reader.hpp; VTK XML .vtu, ascii, binary
// or appended, zlib or not, vtu_reader.hpp); writing uses our own writers
// (.msh 4.1 and 2.2 ASCII, legacy ASCII .vtk, .vtu, Medit .mesh) because gmsh's writers print
// coordinates with too few digits (%.16g) for bit-exact round trips; ours print the shortest
// text that reads back to the same double.
//
// Round trip (read -> write -> read): bit-identical coordinates, the same cells in the same
// order, and
//   .msh : the same MeshData (model entities, boundaries, physical groups and their names;
//          entity names excepted: the format has no place for them);
//   .mesh: the same element refs (cells, facets, 3D lines); vertex classification is
//          re-derived by gmsh (lowest-dimensional element entity touching the vertex), points,
//          model boundaries and physical groups are lost;
//   .vtk, .vtu: coordinates, cells and regions (CellEntityIds); the rest of the classification
//          is inferred again on reading.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "io/cell_facet_sort.hpp"
#include "io/gmsh_shape.hpp"
#include "io/infer_classification.hpp"
#include "io/mesh_data.hpp"
#include "io/mesh_file_error.hpp"
#include "io/validate_mesh_data.hpp"

namespace meshswap::io {

/// The cell data names a cell's region tag is looked for under (in a .vtk file's CELL_DATA, a
/// .vtu file's CellData;
/// by the Python module in a meshio mesh), most preferred first: ours and VTK's, then meshio's.
inline constexpr std::string_view kRegionArrayNames[] = {"CellEntityIds", "gmsh:geometrical", "gmsh:physical",
                                                         "medit:ref"};

/// What a caller may ask of a read (read_mesh, checked_mesh) beside the mesh.
struct ReadHooks {
  /// Receives the sort of the cells' facets the checks made, for a database build
  /// (db::from_mesh_data) to match the facets without looking them up.
  CellFacetSort* sort = nullptr;
  /// Called on a second thread with the mesh once its cells are oriented, while the facet
  /// checks and the inference run: it may read dim, xyz and cells alone (the checks change
  /// the rest). The read waits for it, and throws what it throws once the checks pass; if
  /// they fail, their error is thrown and its is dropped.
  std::function<void(const MeshData&)> beside_checks = nullptr;
};

/// What a read did to the data beyond copying it.
struct ReadReport {
  std::size_t reoriented_cells = 0;      ///< cells whose orientation was flipped
  bool all_reoriented = false;           ///< every cell was inverted (the whole file's convention)
  bool classification_inferred = false;  ///< file had no facet classification: see infer_boundary_classification
  std::size_t inferred_model_faces = 0;  ///< model entities of dimension dim-1 made by the inference
  std::size_t regions = 0;               ///< model entities of dimension dim (regions) of the mesh read
  std::size_t faces = 0;                 ///< distinct facets of the cells (3D: faces, 2D: edges), interior ones too
  std::string msh_version;               ///< .msh: the file's version ("2.2", "4.1"); empty for other formats
  bool msh_binary = false;               ///< .msh: the file is binary (file type 1)
  std::string regions_from;              ///< .vtk, .vtu: the cell data array the regions came from (empty: one region)
  std::string regions_section;           ///< .vtk, .vtu: the section that array is in (CELL_DATA, CellData)
  std::string regions_ignored;           ///< .vtk, .vtu: why a cell data array of a region name was not used
  std::size_t merged_facet_copies = 0;   ///< .mesh: facets listed again (CGAL: once per side), dropped
  std::size_t interface_faces_from_pairs = 0;  ///< .mesh: model faces made for interfaces named by a pair of refs
};

/// Reads a mesh file, chosen by extension (.msh, .vtk, .vtu, .mesh); the file's structure is checked
/// before gmsh sees it, so truncated or miscounted files are errors (see file_structure.hpp).
/// Classification: a .msh or .mesh file's elementary entities are the model (ModelRef =
/// gmsh's (dim, tag)), with names, boundaries and physical groups as gmsh reports them;
/// vertices are classified on the entity gmsh puts them on (msh 4.1: its node block; msh 2.2
/// and .mesh: the lowest-dimensional entity of an element touching the vertex). Returns a MeshData that
/// satisfies every invariant of mesh_data.hpp, or throws MeshFileError naming the file and
/// the reason; never returns a partial mesh. Inverted cells are re-oriented (two vertices
/// swapped) and counted in *report. A file that lists no facets (every .vtk) is classified by
/// infer_boundary_classification (every .vtu too). A .mesh file's facet listed more than once is one facet
/// (facet_copies.hpp: CGAL lists each twice); any other format's is an error. A file that
/// lists some boundary facets but not all is an error. A partitioned .msh file (one with
/// $PartitionedEntities) is an error that says where such files are read (io/msh_parts.hpp,
/// meshswap-mpi). The result is in a canonical order: vertices, cells, facets and lower elements by
/// the file's node/element tag (file order for .vtk/.mesh), lower elements points first then
/// lines, model entities and physical groups by (dim, tag), a group's entity tags increasing.
/// Vertex and cell numbers in messages are 0-based positions in the MeshData (for .msh
/// files: in increasing order of node/element tag).
/// A file our own readers do not take (.msh 2.2, .mesh, an unusual .msh 4.1) is read by gmsh,
/// loaded then (io/gmsh_calls.hpp): that uses gmsh's global state (see GmshSession), which is
/// not thread-safe, and clears gmsh's models.
/// `hooks` asks for more than the mesh (ReadHooks).
MeshData read_mesh(const std::filesystem::path& file, ReadReport* report = nullptr, const ReadHooks& hooks = {});

/// The shape meshed by gmsh (gmsh_shape.hpp), as read_mesh would return it from a .msh file
/// of that mesh, with the same checks; `label` names it in messages. Loads gmsh
/// (io/gmsh_calls.hpp); throws std::runtime_error if gmsh cannot be loaded or fails. Uses
/// gmsh's global state: not thread-safe.
MeshData mesh_gmsh_shape(const GmshShape& shape, const std::string& label, ReadReport* report = nullptr);

/// A mesh made in memory (e.g. from arrays of points and cells) as read_mesh would return it
/// from a file: the same checks, re-orientation of inverted cells and, when no facet is
/// listed, the inferred classification; `label` names it in messages (MeshFileError).
MeshData checked_mesh(MeshData mesh, const std::string& label, ReadReport* report = nullptr,
                      const ReadHooks& hooks = {});

/// The formats written: by the file's extension (.msh: 4.1 text), or named (`--format`);
/// msh41_binary is gmsh's binary 4.1 (file type 1, this machine's byte order). .vtu
/// (VTK XML, for ParaView: cells and their regions as CellEntityIds) is written in ascii and
/// read back by read_mesh, as are the other VTK XML encodings.
enum class OutputFormat { by_extension, msh41, msh41_binary, msh22, vtk, vtu, medit };

/// "msh41", "msh41-binary", "msh22", "vtk", "vtu", "mesh" (the command line's names); nullopt
/// for another.
std::optional<OutputFormat> parse_output_format(std::string_view name);
const char* output_format_name(OutputFormat format);
/// "msh41, msh41-binary, msh22, vtk, vtu, mesh": the names, for messages.
std::string output_format_names();

/// MeshFileError unless `format` fits the file's extension (msh41, msh41-binary, msh22: .msh; vtk:
/// .vtk; vtu: .vtu; medit: .mesh; by_extension: any of them).
void check_output_format(const std::filesystem::path& file, OutputFormat format);

/// Writes `mesh` (which must satisfy validate_mesh_data) in `format` (check_output_format).
void write_mesh(const MeshData& mesh, const std::filesystem::path& file, OutputFormat format);

/// Writes `mesh` (which must satisfy validate_mesh_data) in the format of the file's extension.
/// The data goes to a temporary file in the same directory, renamed into place only when
/// complete; on failure no output file remains and MeshFileError(file, why) is thrown. The
/// validation's checks of the cells and facets run on a second thread beside the writing
/// (those of the arrays and the classification, which the writers read by, before it): a mesh
/// they refuse is said as "refusing to write an invalid mesh: ...", and leaves no file.
void write_mesh(const MeshData& mesh, const std::filesystem::path& file);

}  // namespace meshswap::io
