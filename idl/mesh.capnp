# The mesh interface: iMesh 1.4 names and meanings, for everything the swap service needs and
# what a user of a mesh expects. Handles (entities, entity sets, tags, iterators) are opaque
# 64-bit values; 0 is never a valid handle. Every call that fails raises an error carrying an
# iBase error code (ErrorType) and a message naming the call and the reason.
@0xf60f8f5e7f0fa47a;

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("meshswap::idl");

enum EntityType {
  # iBase_EntityType: an entity's topological dimension.
  vertex @0;
  edge @1;
  face @2;
  region @3;
  allTypes @4;
  # Any type (a wildcard in queries).
}

enum EntityTopology {
  # iMesh_EntityTopology.
  point @0;
  lineSegment @1;
  polygon @2;
  triangle @3;
  quadrilateral @4;
  polyhedron @5;
  tetrahedron @6;
  hexahedron @7;
  prism @8;
  pyramid @9;
  septahedron @10;
  allTopologies @11;
  # Any topology (a wildcard in queries).
}

enum CreationStatus {
  # iBase_CreationStatus: what createEnt did.
  new @0;
  # A new entity was made.
  alreadyExisted @1;
  # An entity with these lower-order entities existed and is returned.
  createdDuplicate @2;
  # Never returned by a database that refuses duplicates (this one).
  creationFailed @3;
  # Never returned: a failed creation raises an error instead.
}

enum StorageOrder {
  # iBase_StorageOrder of coordinate arrays.
  blocked @0;
  # xxx...yyy...zzz...
  interleaved @1;
  # xyzxyz...
}

enum TagValueType {
  # iBase_TagValueType.
  bytes @0;
  integer @1;
  double @2;
  entityHandle @3;
  entitySetHandle @4;
}

enum ErrorType {
  # iBase_ErrorType (iBase 1.4): the code every error of these interfaces carries.
  success @0;
  meshAlreadyLoaded @1;
  fileNotFound @2;
  fileWriteError @3;
  nilArray @4;
  badArraySize @5;
  badArrayDimension @6;
  invalidEntityHandle @7;
  invalidEntityCount @8;
  invalidEntityType @9;
  invalidEntityTopology @10;
  badTypeAndTopo @11;
  entityCreationError @12;
  invalidTagHandle @13;
  tagNotFound @14;
  tagAlreadyExists @15;
  tagInUse @16;
  invalidEntitysetHandle @17;
  invalidIteratorHandle @18;
  invalidArgument @19;
  memoryAllocationFailed @20;
  notSupported @21;
  failure @22;
}

interface Mesh {
  # One mesh instance (iMesh_Instance). Simplicial: vertices, and edges/triangles (2D) or
  # triangles/tetrahedra (3D).

  # ---- the instance ------------------------------------------------------------------------

  getRootSet @0 () -> (set :UInt64);
  # The root set: every entity of the mesh.
  getGeometricDimension @1 () -> (dim :Int32);
  # 2 or 3.
  load @2 (set :UInt64, name :Text, options :Text) -> ();
  # Reads the mesh file `name` (a path where the database runs) into the set. Options: "".
  save @3 (set :UInt64, name :Text, options :Text) -> ();
  # Writes the set (the root set: the whole mesh) to the file `name`. Options: "" (the format
  # of the name's extension; .msh: 4.1) or "format=F", F one of msh41, msh22, vtk, vtu, mesh.

  # ---- counts and entities -----------------------------------------------------------------

  getNumOfType @4 (set :UInt64, type :EntityType) -> (count :Int32);
  # The number of entities of this type in the set.
  getNumOfTopo @5 (set :UInt64, topo :EntityTopology) -> (count :Int32);
  # The number of entities of this topology in the set.
  getEntities @6 (set :UInt64, type :EntityType, topo :EntityTopology) -> (entities :List(UInt64));
  # Every entity of the set of this type and topology (a block call).
  getEntType @7 (entity :UInt64) -> (type :EntityType);
  # The entity's type.
  getEntTopo @8 (entity :UInt64) -> (topo :EntityTopology);
  # The entity's topology.
  getEntArrType @9 (entities :List(UInt64)) -> (types :List(EntityType));
  # getEntType for many entities.

  # ---- iterators (they survive deletion of any entity, the next one included) --------------

  initEntIter @10 (set :UInt64, type :EntityType, topo :EntityTopology) -> (iterator :UInt64);
  # An iterator over the set's entities of this type and topology.
  getNextEntIter @11 (iterator :UInt64) -> (entity :UInt64, hasData :Bool);
  # The next entity; hasData false (and entity 0) at the end.
  resetEntIter @12 (iterator :UInt64) -> ();
  # Back to the first entity.
  endEntIter @13 (iterator :UInt64) -> ();
  # Frees the iterator; its handle is invalid afterwards.

  # ---- adjacency and coordinates -----------------------------------------------------------

  getEntAdj @14 (entity :UInt64, typeRequested :EntityType) -> (adjacent :List(UInt64));
  # The entities of the requested type adjacent to the entity, in a fixed order: a cell's
  # vertices (positively oriented) and facets (facet i opposite vertex i) in local order; a
  # facet's vertices, and its cells by side (the cell it faces outward from first); a vertex's
  # cells.
  getEntArrAdj @15 (entities :List(UInt64), typeRequested :EntityType)
      -> (adjacent :List(UInt64), offsets :List(Int32));
  # getEntAdj for many entities: entity i's adjacent entities are
  # adjacent[offsets[i] .. offsets[i+1]); offsets has one more element than entities.
  getVtxCoord @16 (vertex :UInt64) -> (x :Float64, y :Float64, z :Float64);
  # One vertex's coordinates.
  getVtxArrCoords @17 (vertices :List(UInt64), order :StorageOrder) -> (coords :List(Float64));
  # Many vertices' coordinates, 3 per vertex, in the storage order asked for.

  # ---- creation and deletion (the paper's order: cells after their facets' vertices exist;
  # ---- facets deleted only after their cells, vertices after everything on them) ----------

  createVtx @18 (x :Float64, y :Float64, z :Float64) -> (vertex :UInt64);
  # A new vertex.
  createVtxArr @19 (order :StorageOrder, coords :List(Float64)) -> (vertices :List(UInt64));
  # New vertices, 3 coordinates each.
  createEnt @20 (topo :EntityTopology, lowerOrderEntities :List(UInt64))
      -> (entity :UInt64, status :CreationStatus);
  # An entity on these vertices (this database takes vertices for every topology): the one
  # that exists (alreadyExisted) or a new one. A new cell must be positively oriented; its
  # missing facets are created with it.
  createEntArr @21 (topo :EntityTopology, lowerOrderEntities :List(UInt64))
      -> (entities :List(UInt64), statuses :List(CreationStatus));
  # createEnt for many entities of one topology, their vertices one after the other.
  deleteEnt @22 (entity :UInt64) -> ();
  # Deletes the entity; its handle is stale afterwards (detected, never reused silently).
  deleteEntArr @23 (entities :List(UInt64)) -> ();
  # deleteEnt for many entities, in order.

  # ---- entity sets -------------------------------------------------------------------------

  createEntSet @24 (isList :Bool) -> (set :UInt64);
  # A new, empty set (isList: ordered with duplicates — this database keeps sets ordered and
  # without duplicates either way).
  destroyEntSet @25 (set :UInt64) -> ();
  # Destroys the set, not its members.
  addEntToSet @26 (entity :UInt64, set :UInt64) -> ();
  # Adds the entity to the set (no effect if it is there).
  addEntArrToSet @27 (entities :List(UInt64), set :UInt64) -> ();
  # addEntToSet for many entities.
  rmvEntFromSet @28 (entity :UInt64, set :UInt64) -> ();
  # Removes the entity from the set (no effect if it is not there).
  rmvEntArrFromSet @29 (entities :List(UInt64), set :UInt64) -> ();
  # rmvEntFromSet for many entities.
  isEntContained @30 (containingSet :UInt64, entity :UInt64) -> (contained :Bool);
  # Whether the set holds the entity.
  isEntArrContained @31 (containingSet :UInt64, entities :List(UInt64)) -> (contained :List(Int32));
  # isEntContained for many entities: 1 or 0 each.

  # ---- tags (on entities and on entity sets) -----------------------------------------------

  createTag @32 (name :Text, size :Int32, type :TagValueType) -> (tag :UInt64);
  # A new tag of `size` values of this type (bytes: `size` bytes) per entity.
  destroyTag @33 (tag :UInt64, forced :Bool) -> ();
  # Destroys the tag; without forced, only when no entity holds a value of it.
  getTagHandle @34 (name :Text) -> (tag :UInt64);
  # The tag of this name.
  getTagType @35 (tag :UInt64) -> (type :TagValueType);
  # The tag's value type.
  setIntData @36 (entity :UInt64, tag :UInt64, value :Int32) -> ();
  # Sets an integer tag's value on an entity or a set.
  getIntData @37 (entity :UInt64, tag :UInt64) -> (value :Int32);
  # An integer tag's value (error tagNotFound when the entity has none).
  setIntArrData @38 (entities :List(UInt64), tag :UInt64, values :List(Int32)) -> ();
  # setIntData for many entities.
  getIntArrData @39 (entities :List(UInt64), tag :UInt64) -> (values :List(Int32));
  # getIntData for many entities.
  setDblData @40 (entity :UInt64, tag :UInt64, value :Float64) -> ();
  # Sets a double tag's value.
  getDblData @41 (entity :UInt64, tag :UInt64) -> (value :Float64);
  # A double tag's value.
  setEHData @42 (entity :UInt64, tag :UInt64, value :UInt64) -> ();
  # Sets an entity-handle tag's value.
  getEHData @43 (entity :UInt64, tag :UInt64) -> (value :UInt64);
  # An entity-handle tag's value.
  setData @44 (entity :UInt64, tag :UInt64, value :Data) -> ();
  # Sets a bytes tag's value (exactly the tag's size).
  getData @45 (entity :UInt64, tag :UInt64) -> (value :Data);
  # A bytes tag's value.
  rmvTag @46 (entity :UInt64, tag :UInt64) -> ();
  # Removes the tag's value from the entity.
  getAllTags @47 (entity :UInt64) -> (tags :List(UInt64));
  # The tags the entity holds a value of.

  # ---- cavity replacement (meshswap's extension: a swap's whole change in one call) --------
  # Optional: a database may offer none of the calls below (replaceCavities, the cavity
  # streams); each then raises ErrorType.notSupported. A client finds out with an empty
  # replaceCavities (no cavities: oldOffsets and newOffsets [0]), which changes nothing, and
  # then swaps through createEnt and deleteEnt and the classification calls (the paper's way;
  # client/views/api_swap_view.cpp). The block call pattern needs them.

  replaceCavities @48 (set :UInt64, tag :UInt64,
                       oldCells :List(UInt64), oldMade :List(UInt32), oldOffsets :List(Int32),
                       newVertices :List(UInt64), newOffsets :List(Int32), newBoundaries :List(UInt64))
      -> (cells :List(UInt64), cellFacets :List(UInt64));
  # Replaces cavities of cells by new cells, one cavity after the other; each is checked
  # whole before any of it is applied, so each happens entirely or not at all.
  # Cavity k: its old cells are oldCells[oldOffsets[k] .. oldOffsets[k+1]), where an entry
  # whose oldMade is j > 0 stands for the j-th cell this call made (oldMade has oldCells'
  # length; 0: the entry is a handle). Its new cells are cells newOffsets[k] .. newOffsets[k+1]
  # of newVertices (dim+1 vertex handles each, positively oriented). The old cells must share
  # one region and the new cells must fill exactly their space: the same volume, every facet
  # the cavity shares with another cell covered from the same side, no facet on three cells.
  # The old cells and the facets inside the cavity are deleted; the new cells go on the
  # region, and new facets too, except facets left on one cell (a boundary reconfiguration:
  # they replace boundary facets of the cavity on the model face newBoundaries[k], a model
  # handle; 0 when the cavity makes none). Boundary facets of the cavity left with no cell
  # are deleted. New cells and facets join `set` (unless it is the root set), and with a tag
  # (non-zero), new facets get the integer value 1 of it.
  # Results: every cell made, in order, and their facets (dim+1 per cell, facet i opposite
  # vertex i) as they were when the cell was made. An error names the failing cavity; the
  # cavities before it stay applied.

  openCavityStream @49 (set :UInt64, tag :UInt64) -> (stream :UInt64);
  # A cavity stream: replaceCavities in batches that need not wait for one another, so that a
  # client can compute the next batch while the mesh applies the last (streamCavities), and
  # that answer together (collectCavities). New cells and facets join `set`, and get `tag`, as
  # in replaceCavities. The handle is the caller's until closeCavityStream.
  streamCavities @50 (stream :UInt64,
                      oldCells :List(UInt64), oldMade :List(UInt32), oldOffsets :List(Int32),
                      newVertices :List(UInt64), newOffsets :List(Int32), newBoundaries :List(UInt64))
      -> stream;
  # Applies the cavities as replaceCavities does, one after the other, except that an oldMade
  # j > 0 stands for the j-th cell the stream has made since its last collectCavities (over
  # every batch). Unanswered, and the mesh may queue a few batches before applying them: the
  # first failure (the batch and cavity named; the cavities before it stay applied, none after
  # it is) ends the stream; every call on it once the failure is known fails with that error
  # (collectCavities always knows it), and a batch sent before that is dropped. Through capnp
  # a failing streamCavities call (one that raises the stream's failure, or names no open
  # stream) fails every later call on this Mesh as well: capnp's rule for a call declared
  # `-> stream`.
  collectCavities @51 (stream :UInt64) -> (cells :List(UInt64), cellFacets :List(UInt64));
  # Every cell the stream has made since its last collectCavities, in order, and their facets
  # (as replaceCavities answers), once every batch sent before is applied; the count of
  # streamCavities' oldMade starts again. Fails with the stream's failure, if any.
  closeCavityStream @52 (stream :UInt64) -> ();
  # Frees the stream (failed or not); its handle is invalid afterwards.
}
