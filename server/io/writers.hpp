#pragma once
// Our writers, one per format, into an OutputFile (internal to io/). Each assumes `mesh`
// satisfies validate_mesh_data.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/mesh_data.hpp"
#include "io/output_file.hpp"

namespace meshswap::io::detail {

void write_msh(const MeshData& mesh, OutputFile& out);    ///< .msh 4.1 ASCII
void write_vtk(const MeshData& mesh, OutputFile& out);    ///< legacy ASCII .vtk
void write_vtu(const MeshData& mesh, OutputFile& out);    ///< VTK XML .vtu, ASCII
void write_medit(const MeshData& mesh, OutputFile& out);  ///< Medit .mesh

void write_msh22(const MeshData& mesh, OutputFile& out);  ///< .msh 2.2 ASCII

/// "x y z" of vertex v, each the shortest text that reads back to the same double.
void put_point(OutputFile& out, const MeshData& mesh, std::size_t v);

/// .msh 4.1: $MeshFormat, $PhysicalNames, $Entities.
void write_msh_header(const MeshData& mesh, OutputFile& out);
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

}  // namespace meshswap::io::detail
