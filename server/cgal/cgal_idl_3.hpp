#pragma once
// The IDL's Mesh, Model and Relations interfaces (idl/) implemented over CGAL's database, a
// C3T3 (cgal_mesh_3.hpp): what the bypass, glue and remote linkages swap through on CGAL.
// The handles are cgal_entities_3.hpp's.
//
// What this database offers of idl/mesh.capnp, and what not (each call it does not offer
// raises notSupported, naming the call and the reason):
//   offered   the instance (getRootSet, getGeometricDimension, load, save), counts, entities,
//             types, iterators, adjacency, coordinates, isEntContained on the root set, and
//             the cavity calls (replaceCavities, the cavity streams), each cavity checked
//             whole before CGAL's own calls apply it (cgal_cavity_check_3.hpp);
//             classification (getEntClassification, getEntArrClassification)
//   not       createVtx, createEnt, deleteEnt and their Arr forms (CGAL's triangulation is
//             changed here by whole cavities only, so that it is valid between any two
//             calls), entity sets other than the root set, tags, setEntClassification
// A client finds out as idl/mesh.capnp says: the cavity calls answer, so both call patterns
// swap through them.
#include <memory>

#include "cgal_mesh_3.hpp"
#include "geom.glue.hpp"
#include "mesh.glue.hpp"
#include "rel.glue.hpp"

namespace meshswap::cgal {

struct CgalInstance3;  // the mesh the three share (cgal_mesh_api_3.hpp)

struct CgalIdl3 {
  std::shared_ptr<idl::glue::MeshApi> mesh;
  std::shared_ptr<idl::glue::ModelApi> model;
  std::shared_ptr<idl::glue::RelationsApi> relations;
  std::shared_ptr<CgalInstance3> instance;
};

/// An empty 3D mesh on CGAL (Mesh.load fills it), its model and its classification.
CgalIdl3 new_cgal_idl_3();
/// The same, loaded with `data` (std::invalid_argument saying why when CGAL refuses it).
CgalIdl3 new_cgal_idl_3(const io::MeshData& data);
/// The C3T3 the interfaces serve; std::logic_error while nothing is loaded.
const CgalMesh3& cgal_mesh_of(const CgalIdl3& idl);

}  // namespace meshswap::cgal
