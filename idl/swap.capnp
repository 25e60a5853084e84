# The swap service (the paper's Appendix II): 2D edge swapping and 3D face and edge swapping
# of a mesh seen only through Mesh, Model and Relations.
@0xd47e4068fe280f62;

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("meshswap::idl");

using import "mesh.capnp".Mesh;
using import "geom.capnp".Model;
using import "rel.capnp".Relations;

enum SwapType {
  # The quality criterion a swap decision uses.
  delaunay @0;
  # 2D: exact in-circle; 3D: exact in-sphere, face swaps only.
  maxMinSine @1;
  # Maximize the smallest sine (2D: of the angles; 3D: of the dihedral angles).
  minMaxAngle @2;
  # Minimize the largest angle (3D: dihedral angle).
  userDefined @3;
  # The QualMeasure given by setUserQualMeasure.
}

interface QualMeasure {
  # A user-defined cell quality, called back by the swap (from any process).

  shouldMinimize @0 () -> (minimize :Bool);
  # True when smaller values are better.
  calcQuality @1 (coords :List(Float64)) -> (quality :Float64);
  # The quality of one cell: 3 coordinates for each of its vertices (3 for a triangle,
  # 4 for a tetrahedron), in the cell's positive orientation.
}

interface Swap {
  # What 2D and 3D swapping share.

  setSwapType @0 (type :SwapType) -> ();
  # The criterion of the next swaps (userDefined needs setUserQualMeasure first).
  setUserQualMeasure @1 (measure :QualMeasure) -> ();
  # The user-defined measure; also sets the swap type to userDefined.
  getSwapType @2 () -> (type :SwapType);
  # The current criterion.
  setSwapRecursion @3 (allowed :Bool) -> ();
  # Whether a swap goes on to what it makes swappable (default: true).
  isRecursionAllowed @4 () -> (allowed :Bool);
  # The recursion setting.
  setMeshData @5 (mesh :Mesh) -> ();
  # The mesh to swap.
  setModelData @6 (model :Model) -> ();
  # The geometric model the mesh is classified on.
  setAssocData @7 (relations :Relations) -> ();
  # The classification of the mesh on the model.
  swap @8 (entity :UInt64) -> (swaps :Int32);
  # Swaps this edge (2D) or face (3D) if the criterion says so, with recursion if allowed;
  # the number of swaps done.
  swapAll @9 (set :UInt64, tag :UInt64) -> (swaps :Int32);
  # Swaps every edge (2D) or face (3D) of the set (the root set: the whole mesh) until no
  # swap improves; with a tag (not 0), only the entities whose integer value of it is not 0.
  # New entities join the set (and get the value 1). The number of swaps done.
}

interface Swap2D extends(Swap) {
  # 2D edge swapping. Nothing beyond Swap.
}

interface Swap3D extends(Swap) {
  # 3D face swapping (2-3, 3-2, 2-2, 4-4) and edge swapping.

  setEdgeSwapping @0 (allowed :Bool) -> ();
  # Whether edge swaps (N tets around an edge to 2N-4) are allowed (default: true).
  isEdgeSwappingAllowed @1 () -> (allowed :Bool);
  # The edge swapping setting.
  setBdryMutable @2 (allowed :Bool) -> ();
  # Whether coplanar boundary faces of one model face may be reconnected (default: false).
  isBdryMutable @3 () -> (allowed :Bool);
  # The boundary setting.
}
