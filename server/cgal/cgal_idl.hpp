#pragma once
// The IDL's Mesh, Model and Relations interfaces (idl/) implemented over CGAL's database, 3D
// (a C3T3: cgal_mesh_3.hpp) and 2D (a constrained triangulation: cgal_mesh_2.hpp): what the
// bypass, glue and remote linkages swap through on CGAL. The handles: cgal_handles.hpp.
//
// What this database offers of idl/mesh.capnp, and what not (each call it does not offer
// raises notSupported, naming the call and the reason):
//   offered   the instance (getRootSet, getGeometricDimension, load, save), counts, entities,
//             types, iterators, adjacency, coordinates, isEntContained on the root set, the
//             cavity calls (replaceCavities, the cavity streams; each cavity checked whole
//             before CGAL's own calls apply it: cgal_cavity_check_3.hpp, and in 2D edge
//             flips only, CgalEntities2::apply_cavity), getEntClassification and its Arr form
//   not       createVtx, createEnt, deleteEnt and their Arr forms (CGAL's triangulation is
//             changed here by whole cavities only, so that it is valid between any two
//             calls), entity sets other than the root set, tags, setEntClassification and
//             rmvEntClassification (classification changes with the cavity calls only)
// A client finds out as idl/mesh.capnp says: the cavity calls answer, so both call patterns
// swap through them.
#include <memory>
#include <string>

#include "api/mesh_interfaces.hpp"
#include "io/mesh_data.hpp"

namespace meshswap::cgal {

class CgalEntities2;
class CgalEntities3;
template <typename Entities>
struct CgalInstance;  // the mesh the three interfaces share (cgal_mesh_api.hpp)

/// The interfaces, and the mesh behind them.
struct CgalIdl : api::MeshInterfaces {
  std::shared_ptr<CgalInstance<CgalEntities2>> instance_2d;  // one of the two, by dimension
  std::shared_ptr<CgalInstance<CgalEntities3>> instance_3d;
};

/// An empty mesh of dimension dim (2 or 3) on CGAL (Mesh.load fills it).
CgalIdl new_cgal_idl(int dim);
/// The same, loaded with `data` (std::invalid_argument saying why when CGAL refuses it).
CgalIdl new_cgal_idl(const io::MeshData& data);

/// CGAL's verdict on the mesh the interfaces serve (cgal::validity_fault: empty when valid),
/// and the mesh as MeshData. std::logic_error while nothing is loaded.
std::string validity_fault(const CgalIdl& idl);
io::MeshData to_mesh_data(const CgalIdl& idl);

}  // namespace meshswap::cgal
