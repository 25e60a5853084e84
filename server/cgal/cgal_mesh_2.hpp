#pragma once
// CgalMesh2: a 2D mesh held in CGAL's Constrained_triangulation_2, the triangulation of the
// convex hull of the mesh's points in which the mesh's own triangles are forced by
// constraints:
//
//   faces of the mesh   the input's triangles: face info region r + 1 for regions[r]
//   other faces         region 0: what fills holes and the rest of the convex hull, and the
//                       infinite faces; never swapped (they are not the mesh)
//   constrained edges   the model edges (boundary, interfaces): face info edge_model[i] =
//                       p + 1 for model edge models[p], kept on both sides; every other
//                       edge is free
//   vertex info         the vertex's place in the input (0, 1, 2 ...)
//
// Loading inserts every point, then every triangle's edges as constraints (which forces the
// input's triangles), then frees the edges that are not model edges.
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::cgal {

struct FaceInfo2 {
  int region = 0;                   // 0: not a face of the mesh
  std::array<int, 3> edge_model{};  // per edge (opposite vertex i): 0, or model edge index + 1
  std::uint64_t serial = 0;         // the IDL's number of the face (cgal_entities_2.hpp); 0: none yet
};

using Kernel2 = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase2 = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel2>;
using FaceBase2 = CGAL::Triangulation_face_base_with_info_2<FaceInfo2, Kernel2, CGAL::Constrained_triangulation_face_base_2<Kernel2>>;
using Tds2 = CGAL::Triangulation_data_structure_2<VertexBase2, FaceBase2>;
using Triangulation2 = CGAL::Constrained_triangulation_2<Kernel2, Tds2, CGAL::Exact_predicates_tag>;

struct CgalMesh2 {
  CgalMesh2() = default;
  CgalMesh2(const CgalMesh2&) = delete;  // the handles below point into ct
  CgalMesh2& operator=(const CgalMesh2&) = delete;

  Triangulation2 ct;
  std::vector<Triangulation2::Vertex_handle> vertices;  // in the input's order
  std::vector<io::ModelRef> regions;                    // face info region - 1 -> region
  std::vector<io::ModelRef> models;                     // edge_model - 1 -> model edge
  io::MeshData rest;  // what CGAL does not hold: vertex classification, model, physicals
};

/// Builds the triangulation from a 2D MeshData (io/mesh_data.hpp's invariants) into an empty
/// `mesh`. Throws std::invalid_argument saying why when CGAL cannot hold it (the forced
/// triangles are not the input's) or the result is not valid (validity_fault).
void load(CgalMesh2& mesh, const io::MeshData& data);

/// The mesh's faces as MeshData: vertices in the input's order, its triangles, its
/// constrained edges.
io::MeshData to_mesh_data(const CgalMesh2& mesh);

/// CGAL's Constrained_triangulation_2::is_valid() (data structure, every finite face
/// counter-clockwise, the hull convex, constraints alike on both sides of an edge), and the
/// face info alike on both sides of every edge. Empty when valid, else the first fault.
std::string validity_fault(const CgalMesh2& mesh);

}  // namespace meshswap::cgal
