#include "cgal_mesh_3.hpp"

#include <CGAL/Mesh_3/tet_soup_to_c3t3.h>

#include <algorithm>
#include <array>
#include <map>
#include <stdexcept>

#include "load_support.hpp"

namespace meshswap::cgal {
namespace {

// (Names of their own in the library: its sources may compile as one unit.)
using Tr3 = Triangulation3;
using Vertex3 = Tr3::Vertex_handle;
using Cell3 = Tr3::Cell_handle;

/// The tet soup loader's facet key: the circular permutation that starts at the least index.
std::array<int, 3> least_first(std::array<int, 3> f) {
  while (f[0] != std::min({f[0], f[1], f[2]})) f = {f[1], f[2], f[0]};
  return f;
}

}  // namespace

void load(CgalMesh3& mesh, const io::MeshData& data) {
  if (data.dim != 3) throw std::invalid_argument("the CGAL database holds 3D meshes here (got dimension " +
                                                 std::to_string(data.dim) + ")");
  std::vector<Tr3::Point> points;
  points.reserve(data.vertex_count());
  for (std::size_t v = 0; v < data.vertex_count(); ++v)
    points.emplace_back(Kernel::Point_3(data.xyz[3 * v], data.xyz[3 * v + 1], data.xyz[3 * v + 2]));

  ModelNumbers region_index(mesh.regions), patch_index(mesh.patches);
  std::vector<std::array<int, 5>> cells(data.cell_count());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    for (std::size_t k = 0; k < 4; ++k) cells[c][k] = static_cast<int>(data.cells[4 * c + k]);
    cells[c][4] = region_index.number_of(data.cell_class[c]);
  }
  std::map<std::array<int, 3>, int> facets;
  for (std::size_t f = 0; f < data.facet_count(); ++f) {
    const std::array<int, 3> key{static_cast<int>(data.facets[3 * f]), static_cast<int>(data.facets[3 * f + 1]),
                                 static_cast<int>(data.facets[3 * f + 2])};
    facets[least_first(key)] = patch_index.number_of(data.facet_class[f]);
  }

  Tr3& tr = mesh.c3t3.triangulation();
  bool built = false;
  try {
    built = CGAL::build_triangulation<Tr3, true>(tr, points, cells, facets, mesh.vertices);
  } catch (const CGAL::Failure_exception& e) {  // its preconditions, where CGAL checks them
    throw std::invalid_argument("CGAL's tet soup loader refuses the cells: " + one_line(e.what()));
  }
  if (!built) throw std::invalid_argument("CGAL's tet soup loader refuses the cells (a facet on more than two cells)");
  mesh.vertices.erase(mesh.vertices.begin());  // [0] was the infinite vertex
  mesh.c3t3.rescan_after_load_of_triangulation();
  mesh.rest = what_cgal_does_not_hold(data);
  if (const std::string fault = validity_fault(mesh); !fault.empty())
    // A triangulation closes the mesh's boundary around its one infinite vertex: a boundary
    // that is not one sphere-like surface (two pieces, a tunnel, an inner void) breaks the
    // Euler relation that is_valid() checks.
    throw std::invalid_argument("not a valid CGAL mesh after loading: " + fault +
                                " (CGAL's triangulation holds a mesh whose boundary is one closed surface around a "
                                "ball: one piece, no tunnel, no inner void)");
}

io::MeshData to_mesh_data(const CgalMesh3& mesh) {
  io::MeshData out = mesh.rest;
  out.xyz.reserve(3 * mesh.vertices.size());
  for (const Vertex3& v : mesh.vertices) {
    const auto& p = v->point();
    out.xyz.insert(out.xyz.end(), {p.x(), p.y(), p.z()});
  }
  const auto place = [](const Vertex3& v) { return static_cast<std::uint32_t>(v->time_stamp() - 1); };
  const Complex3& c3t3 = mesh.c3t3;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    for (int k = 0; k < 4; ++k) out.cells.push_back(place(c->vertex(k)));
    out.cell_class.push_back(mesh.regions.at(static_cast<std::size_t>(c->subdomain_index() - 1)));
  }
  for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    const auto [c, i] = *f;
    for (int k = 1; k < 4; ++k) out.facets.push_back(place(c->vertex((i + k) % 4)));
    out.facet_class.push_back(mesh.patches.at(static_cast<std::size_t>(c->surface_patch_index(i) - 1)));
  }
  return out;
}

std::string validity_fault(const CgalMesh3& mesh) {
  const Complex3& c3t3 = mesh.c3t3;
  const Tr3& tr = c3t3.triangulation();
  const std::string why = "CGAL's Triangulation_data_structure_3::is_valid() fails";
  try {
    if (!tr.tds().is_valid()) return why;
  } catch (const CGAL::Failure_exception& e) {  // is_valid asserts, where CGAL's assertions are on
    return why + ": " + one_line(e.what());
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (mesh.vertices[i]->time_stamp() != i + 1) return "vertex " + std::to_string(i) + " out of the input's order";
  std::size_t cells = 0, facets = 0;
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    const auto at = [&](int k) { return c->vertex(k)->point().point(); };
    if (CGAL::orientation(at(0), at(1), at(2), at(3)) != CGAL::POSITIVE) return "a finite cell is not positively oriented";
  }
  for (auto c = tr.all_cells_begin(); c != tr.all_cells_end(); ++c) {
    cells += c3t3.is_in_complex(c);
    for (int i = 0; i < 4; ++i) {
      const Cell3 n = c->neighbor(i);
      const int j = n->index(c);
      if (c->surface_patch_index(i) != n->surface_patch_index(j)) return "a facet's two sides name different patches";
      if (c3t3.is_in_complex(c) != c3t3.is_in_complex(n) && c->surface_patch_index(i) == 0)
        return "a facet of the complex's boundary has no surface patch";
      if (&*c < &*n) facets += c->surface_patch_index(i) != 0;
    }
  }
  if (cells != c3t3.number_of_cells_in_complex() || facets != c3t3.number_of_facets_in_complex())
    return "the complex's counts of cells and facets disagree with its cells and facets";
  return {};
}

}  // namespace meshswap::cgal
