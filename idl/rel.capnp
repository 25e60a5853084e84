# Relations between a mesh and its geometric model (iRel's names, the part the swap needs):
# the classification of each mesh entity on the model entity it lies in.
@0xe02091428933b56b;

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("meshswap::idl");

interface Relations {
  # The classification of one mesh on one model.

  getEntClassification @0 (entity :UInt64) -> (modelEntity :UInt64);
  # The model entity the mesh entity is classified on (0: unclassified).
  getEntArrClassification @1 (entities :List(UInt64)) -> (modelEntities :List(UInt64));
  # getEntClassification for many mesh entities.
  setEntClassification @2 (entity :UInt64, modelEntity :UInt64) -> ();
  # Classifies the mesh entity on the model entity.
  setEntArrClassification @3 (entities :List(UInt64), modelEntities :List(UInt64)) -> ();
  # setEntClassification for many: entity i on model entity i.
  rmvEntClassification @4 (entity :UInt64) -> ();
  # Leaves the mesh entity unclassified.
}
