// .vtu (VTK XML UnstructuredGrid, ASCII), the file ParaView prefers: the cells and, as cell
// data, their region tags under the name our legacy .vtk uses (CellEntityIds), and VTK's
// three cell arrays. Coordinates with 17 significant digits, as every writer of ours.
//   <VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian">
//     <UnstructuredGrid><Piece NumberOfPoints NumberOfCells>
//       <Points> Float64 x3 </Points>
//       <Cells> connectivity (Int64), offsets (Int64), types (UInt8: 5 triangle, 10 tet) </Cells>
//       <CellData Scalars="CellEntityIds"> Int32 </CellData>
#include "io/writers.hpp"

namespace meshswap::io::detail {
namespace {

void open_array(OutputFile& out, const char* type, const char* name, int components = 1) {
  out.put("        <DataArray type=\"").put(type).put("\" Name=\"").put(name).put("\"");
  if (components > 1) out.put(" NumberOfComponents=\"").put(static_cast<std::int64_t>(components)).put("\"");
  out.put(" format=\"ascii\">\n");
}

void close_array(OutputFile& out) { out.put("        </DataArray>\n"); }

void write_points(const MeshData& mesh, OutputFile& out) {
  out.put("      <Points>\n");
  open_array(out, "Float64", "Points", 3);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    out.put("          ");
    put_point(out, mesh, v);
    out.put("\n");
  }
  close_array(out);
  out.put("      </Points>\n");
}

void write_cells(const MeshData& mesh, OutputFile& out) {
  const auto per = static_cast<std::size_t>(mesh.dim + 1);
  out.put("      <Cells>\n");
  open_array(out, "Int64", "connectivity");
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    out.put("          ");
    for (std::size_t k = 0; k < per; ++k) out.put(k ? " " : "").put(static_cast<std::int64_t>(mesh.cells[c * per + k]));
    out.put("\n");
  }
  close_array(out);
  open_array(out, "Int64", "offsets");
  for (std::size_t c = 1; c <= mesh.cell_count(); ++c) out.put("          ").put(static_cast<std::int64_t>(c * per)).put("\n");
  close_array(out);
  open_array(out, "UInt8", "types");
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) out.put(mesh.dim == 3 ? "          10\n" : "          5\n");
  close_array(out);
  out.put("      </Cells>\n");
}

void write_regions(const MeshData& mesh, OutputFile& out) {
  out.put("      <CellData Scalars=\"CellEntityIds\">\n");
  open_array(out, "Int32", "CellEntityIds");
  for (const auto& r : mesh.cell_class) out.put("          ").put(static_cast<std::int64_t>(r.tag)).put("\n");
  close_array(out);
  out.put("      </CellData>\n");
}

}  // namespace

void write_vtu(const MeshData& mesh, OutputFile& out) {
  out.put("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n");
  out.put("  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"").put(static_cast<std::int64_t>(mesh.vertex_count()));
  out.put("\" NumberOfCells=\"").put(static_cast<std::int64_t>(mesh.cell_count())).put("\">\n");
  write_points(mesh, out);
  write_cells(mesh, out);
  write_regions(mesh, out);
  out.put("    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
}

}  // namespace meshswap::io::detail
