# The geometric model a mesh is classified on (iGeom's names, the part the swap needs):
# model entities of dimension 0 (points), 1 (curves), 2 (surfaces) and 3 (regions), with
# their boundary adjacency. Model entity handles are opaque 64-bit values, never 0.
@0xe5a314c0290e1c90;

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("meshswap::idl");

interface Model {
  # One geometric model.

  getNumOfType @0 (dim :Int32) -> (count :Int32);
  # The number of model entities of this dimension (0..3).
  getEntities @1 (dim :Int32) -> (entities :List(UInt64));
  # The model entities of this dimension, in a fixed order.
  getEntType @2 (entity :UInt64) -> (dim :Int32);
  # The model entity's dimension.
  getEntArrType @3 (entities :List(UInt64)) -> (dims :List(Int32));
  # getEntType for many model entities.
  getEntId @4 (entity :UInt64) -> (id :Int32);
  # The model entity's id within its dimension (the elementary tag of a .msh file).
  getEntAdj @5 (entity :UInt64, dimRequested :Int32) -> (adjacent :List(UInt64));
  # The model entities of the requested dimension that bound the entity (lower dimension)
  # or that it bounds (higher dimension).
}
