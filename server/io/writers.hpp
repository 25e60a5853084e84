#pragma once
// Our writers, one per format, into an OutputFile (internal to io/). Each assumes `mesh`
// satisfies validate_mesh_data.
#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <map>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "io/mesh_data.hpp"
#include "io/mesh_io.hpp"
#include "io/msh_words.hpp"
#include "io/output_file.hpp"

namespace meshswap::io::detail {

void write_msh(const MeshData& mesh, OutputFile& out, bool binary);  ///< .msh 4.1, text or binary
void write_vtk(const MeshData& mesh, OutputFile& out);    ///< legacy ASCII .vtk
void write_vtu(const MeshData& mesh, OutputFile& out);    ///< VTK XML .vtu, ASCII
void write_medit(const MeshData& mesh, OutputFile& out);  ///< Medit .mesh

void write_msh22(const MeshData& mesh, OutputFile& out);  ///< .msh 2.2 ASCII

/// write_mesh after its validation: the writer of `format` (by_extension: the file's) into a
/// temporary file, then `before_commit` (if any; what it throws leaves no file), then the
/// temporary renamed to `file`.
void write_valid_mesh(const MeshData& mesh, const std::filesystem::path& file, OutputFormat format,
                      const std::function<void()>& before_commit = {});

/// "x y z" of vertex v, each the shortest text that reads back to the same double.
void put_point(OutputFile& out, const MeshData& mesh, std::size_t v);

/// .msh 4.1: $MeshFormat, $PhysicalNames, $Entities; text or binary (msh_words.hpp).
void write_msh_header(const MeshData& mesh, OutputFile& out, bool binary);
/// .msh (2.2 and 4.1): $PhysicalNames of the named groups; none if no group has a name.
void write_physical_names(const MeshData& mesh, OutputFile& out);

/// A list of elements of one gmsh type, as MeshData stores them.
struct ElementSet {
  int type;                                  ///< gmsh type: 15 point, 1 line, 2 triangle, 4 tet
  std::size_t nodes;                         ///< vertices per element
  const std::vector<std::uint32_t>* vertices;
  const std::vector<ModelRef>* classes;
  int dim() const { return static_cast<int>(nodes) - 1; }  ///< the elements' (simplices')
};

/// Cells, facets, then the lower elements, in the order a .msh file numbers them (1, 2, ...).
std::vector<ElementSet> element_sets(const MeshData& mesh);

/// What .msh 4.1 says of a model entity in a file: the box of the vertices on it (classified
/// on it, or of elements on it) and its physical groups.
struct EntityInfo {
  std::array<double, 3> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
  std::array<double, 3> hi{-lo[0], -lo[1], -lo[2]};
  std::vector<int> physicals;
  void add(const double* p) {
    for (std::size_t k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
  bool empty() const { return lo[0] > hi[0]; }
};

/// Every model entity's, and every entity's a vertex or element is on.
std::map<ModelRef, EntityInfo> entity_infos(const MeshData& mesh);

/// One $Nodes block of .msh 4.1 on `entity` (as the file names it): "dim tag 0 n", the n node
/// tags (tag_of(v)), then the n points.
template <class Vertices, class TagOf>
void put_node_block(MshWords& out, const MeshData& mesh, const ModelRef& entity, const Vertices& vertices, TagOf tag_of) {
  out.i32(entity.dim).i32(entity.tag).i32(0).u64(vertices.size()).line();
  for (const auto v : vertices) out.u64(static_cast<std::uint64_t>(tag_of(v))).line();
  for (const auto v : vertices) {
    const double* p = &mesh.xyz[3 * static_cast<std::size_t>(v)];
    out.f64(p[0]).f64(p[1]).f64(p[2]).line();
  }
}

}  // namespace meshswap::io::detail
