#pragma once
// CgalMesh3: a 3D mesh held in CGAL's own mesh database, a Mesh_complex_3_in_triangulation_3
// (C3T3) over Mesh_3's regular triangulation — the type a CGAL user's Mesh_3 run or Medit
// reader gives, with int subdomain and surface patch indices.
//
//   cells of the complex  the mesh's tets; subdomain index r + 1 for region regions[r]
//                         (0, CGAL's "not in the complex", is never a region)
//   facets of the complex the boundary and interface triangles; surface patch index p + 1
//                         for model face patches[p] (0: no patch), kept on both sides
//   infinite cells        one on each boundary facet (CGAL's convention: the triangulation
//                         closes around the infinite vertex), outside the complex
//
// CGAL stores no faces (a facet is a cell and an index, two names per facet) and reuses a
// deleted cell's memory: what swap3d/swap_view_3d.hpp allows. The vertices are created in
// the input's order, so their time stamps are 1, 2, 3 ... (the infinite vertex's is 0).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_triangulation_3.h>

#include <cstdint>
#include <string>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using IndexDomain = CGAL::Labeled_mesh_domain_3<Kernel, int, int>;  // for its index types only
using Triangulation3 = CGAL::Mesh_triangulation_3<IndexDomain, CGAL::Default, CGAL::Sequential_tag>::type;
using Complex3 = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation3>;

struct CgalMesh3 {
  CgalMesh3() = default;
  CgalMesh3(const CgalMesh3&) = delete;  // the handles below point into c3t3
  CgalMesh3& operator=(const CgalMesh3&) = delete;

  Complex3 c3t3;
  std::vector<Triangulation3::Vertex_handle> vertices;  // in the input's order
  std::vector<io::ModelRef> regions;                    // subdomain index - 1 -> region
  std::vector<io::ModelRef> patches;                    // surface patch index - 1 -> model face
  io::MeshData rest;  // what CGAL does not hold: vertex classification, lower elements, model, physicals
};

/// Builds the C3T3 from a 3D MeshData (io/mesh_data.hpp's invariants) with CGAL's own tet
/// soup loader (Mesh_3/tet_soup_to_c3t3.h), into an empty `mesh`. Throws
/// std::invalid_argument saying why when CGAL refuses the cells or the result is not valid
/// (validity_fault).
void load(CgalMesh3& mesh, const io::MeshData& data);

/// The complex as MeshData: vertices in the input's order, the complex's cells, its facets.
io::MeshData to_mesh_data(const CgalMesh3& mesh);

/// CGAL's validity as a swap can keep it: the triangulation data structure's is_valid()
/// (CGAL's combinatorial check), every finite cell positive by CGAL's exact orientation
/// predicate, every facet of the complex's boundary with its patch on both sides, and the
/// complex's counts equal to its cells and facets. Empty when valid, else the first fault.
std::string validity_fault(const CgalMesh3& mesh);

}  // namespace meshswap::cgal
