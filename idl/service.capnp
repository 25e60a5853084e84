# What a meshswap-server offers a client that connects (its bootstrap capability). Each
# client's objects are its own: when the client goes, the server frees them.
@0xf5eab75f993e5084;

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("meshswap::idl");

using import "mesh.capnp".Mesh;
using import "geom.capnp".Model;
using import "rel.capnp".Relations;
using import "swap.capnp".Swap2D;
using import "swap.capnp".Swap3D;

interface Service {
  # The server's front door.

  newMesh @0 (dim :Int32) -> (mesh :Mesh, model :Model, relations :Relations);
  # An empty mesh of this dimension (2 or 3; Mesh.load may replace it by a file's) held by the
  # server, with its model and classification.
  newSwap2D @1 () -> (swap :Swap2D);
  # A 2D swap service that runs in the server, on a mesh the server holds.
  newSwap3D @2 () -> (swap :Swap3D);
  # A 3D swap service that runs in the server, on a mesh the server holds.
  sharedMesh @3 () -> (mesh :Mesh, model :Model, relations :Relations);
  # The mesh the server was started with (meshswap-server --mesh FILE), the same one for
  # every client; an error when it was started without one.
}
