#pragma once
// Classification for a mesh whose file has none (no facets listed, e.g. every .vtk file).
#include "io/mesh_data.hpp"

namespace meshswap::io {

/// Angle (degrees) below which two neighbouring boundary facets count as one flat model face.
/// 30 degrees is the usual default feature angle of mesh tools (VTK/ParaView feature edges):
/// the 90 degree edges of a cube separate its 6 faces, while a curved surface approximated
/// with more than 12 segments per full turn (neighbours turning by less than 30 degrees)
/// stays one face. Only neighbours are compared, so a smoothly curved surface is one face
/// however much it turns in total.
inline constexpr double kFlatnessToleranceDegrees = 30.0;

/// Rebuilds the classification of `mesh` from its cells (which must already satisfy the cell
/// invariants: valid, positive, not flat, no duplicates, no facet on more than two cells).
///  - Regions: kept if every cell is classified on a model entity of dimension dim; otherwise
///    every cell goes to the one region (dim, 1).
///  - Faces (model entities of dimension dim-1): every boundary facet and every facet between
///    two regions is listed, oriented outward from its cell (from the cell of the smaller
///    region for an interface), and facets are grouped into connected components across
///    their ridges (3D: edges; 2D: vertices) where the neighbours have the same regions on
///    both sides and their normals differ by less than kFlatnessToleranceDegrees. In 2D the
///    same rule groups boundary edges into curves by straightness: a polygonal disk with many
///    sides is one closed curve without vertices, a square gives 4 curves.
///  - 3D model edges: the mesh edges where facets of different faces meet, grouped by the set
///    of faces around them into connected chains; each gets line elements in `lower`.
///  - Model vertices: in 2D, vertices where different curves meet; in 3D, ends of chains and
///    vertices where chains of different face sets meet (a cube's corners), and vertices
///    where faces touch without a shared edge. Each gets a point element in `lower`.
///  - Vertices are classified on the lowest-dimensional model entity they touch (an unused
///    vertex on the first region). Boundary relations are filled in.
/// Model entities and lower elements below dimension dim are replaced (the new ones marked
/// `inferred`); physical groups below
/// dimension dim are dropped, as are entities of groups that are no longer in the model.
/// Tags are 1, 2, ... per dimension: faces in order of their first facet (facets are listed
/// in order of their sorted vertex indices, so a swap that keeps the boundary keeps the
/// tags), model edges in order of their smallest mesh edge, model vertices
/// in order of mesh vertex index. Deterministic: the same cells give the same result.
void infer_boundary_classification(MeshData& mesh);

}  // namespace meshswap::io
