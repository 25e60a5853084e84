// Legacy ASCII .vtk and Medit .mesh writers.
//   .vtk : POINTS (double), CELLS, CELL_TYPES (5 triangle, 10 tet), CELL_DATA "CellEntityIds"
//          = region tag (for viewers: gmsh does not read it back).
//   .mesh: Dimension 3 always (gmsh 4.8 reads "x y z ref" per vertex whatever the
//          dimension), 1-based indices, ref = model tag: Vertices (of the vertex's entity),
//          Edges (2D facets, 3D lines), Triangles (2D cells, 3D facets), Tetrahedra.
#include "io/writers.hpp"

namespace meshswap::io::detail {
namespace {

void medit_section(OutputFile& out, const char* keyword, const std::vector<std::uint32_t>& vertices,
                   const std::vector<ModelRef>& classes) {
  if (classes.empty()) return;
  const std::size_t per = vertices.size() / classes.size();
  out.put(keyword).put("\n").put(static_cast<std::int64_t>(classes.size())).put("\n");
  for (std::size_t i = 0; i < classes.size(); ++i) {
    for (std::size_t k = 0; k < per; ++k) out.put(static_cast<std::int64_t>(vertices[i * per + k]) + 1).put(" ");
    out.put(static_cast<std::int64_t>(classes[i].tag)).put("\n");
  }
}

}  // namespace

void put_point(OutputFile& out, const MeshData& mesh, std::size_t v) {
  out.put_double(mesh.xyz[3 * v]).put(" ").put_double(mesh.xyz[3 * v + 1]).put(" ").put_double(mesh.xyz[3 * v + 2]);
}

void write_vtk(const MeshData& mesh, OutputFile& out) {
  const auto cells = static_cast<std::int64_t>(mesh.cell_count());
  const auto per = static_cast<std::size_t>(mesh.dim + 1);
  out.put("# vtk DataFile Version 2.0\nmeshswap\nASCII\nDATASET UNSTRUCTURED_GRID\n");
  out.put("POINTS ").put(static_cast<std::int64_t>(mesh.vertex_count())).put(" double\n");
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) put_point(out, mesh, v), out.put("\n");
  out.put("CELLS ").put(cells).put(" ").put(cells * static_cast<std::int64_t>(per + 1)).put("\n");
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    out.put(static_cast<std::int64_t>(per));
    for (std::size_t k = 0; k < per; ++k) out.put(" ").put(static_cast<std::int64_t>(mesh.cells[c * per + k]));
    out.put("\n");
  }
  out.put("CELL_TYPES ").put(cells).put("\n");
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) out.put(mesh.dim == 3 ? "10\n" : "5\n");
  out.put("CELL_DATA ").put(cells).put("\nSCALARS CellEntityIds int 1\nLOOKUP_TABLE default\n");
  for (const auto& r : mesh.cell_class) out.put(static_cast<std::int64_t>(r.tag)).put("\n");
}

void write_medit(const MeshData& mesh, OutputFile& out) {
  out.put("MeshVersionFormatted 2\nDimension 3\nVertices\n").put(static_cast<std::int64_t>(mesh.vertex_count())).put("\n");
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    put_point(out, mesh, v), out.put(" ").put(static_cast<std::int64_t>(mesh.vertex_class[v].tag)).put("\n");
  if (mesh.dim == 2) {
    medit_section(out, "Edges", mesh.facets, mesh.facet_class);
    medit_section(out, "Triangles", mesh.cells, mesh.cell_class);
  } else {
    for (const auto& lower : mesh.lower)
      if (lower.dim == 1) medit_section(out, "Edges", lower.vertices, lower.classes);
    medit_section(out, "Triangles", mesh.facets, mesh.facet_class);
    medit_section(out, "Tetrahedra", mesh.cells, mesh.cell_class);
  }
  out.put("End\n");
}

}  // namespace meshswap::io::detail
