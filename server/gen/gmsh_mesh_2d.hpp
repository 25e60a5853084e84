#pragma once
// Reads the current gmsh model, meshed in 2D with linear triangles in the plane z = 0, into a
// MeshData. The caller holds an io::GmshSession.
//   vertices: the nodes of each model entity without its boundary (getNodes with
//     includeBoundary = false), entities taken by dimension then tag; each vertex is
//     classified on the entity it came from;
//   cells: the triangles of each surface, made counter-clockwise, on that surface (2, tag);
//   facets: the line elements of each curve, on that curve (1, tag), each directed as in its
//     (first) triangle, so the domain is on its left;
//   lower: the point elements of the model vertices;
//   model: every entity by (dim, tag), with the tags of its boundary (getBoundary, unoriented,
//     each once, increasing);
//   physicals: gmsh's physical groups by (dim, tag), with their names.
#include "io/mesh_data.hpp"

namespace meshswap::gen {

/// Throws std::runtime_error if the mesh is not planar at z = 0, or holds an element other
/// than 3-node triangles, 2-node lines and points, or a flat triangle.
io::MeshData mesh_data_from_gmsh_2d();

}  // namespace meshswap::gen
