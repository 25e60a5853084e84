#pragma once
// DbMesh: the Mesh interface (idl/mesh.capnp) implemented on meshswap's database. Every call
// checks its handles (stale, foreign or of the wrong kind: a DbError with iBase's code that
// names the call) and leaves the mesh unchanged when it fails.
#include <memory>

#include "api/cavity_lists.hpp"
#include "api/mesh_instance.hpp"
#include "mesh.glue.hpp"

namespace meshswap::api {

using idl::CreationStatus;
using idl::EntityTopology;
using idl::EntityType;
using idl::StorageOrder;
using idl::TagValueType;

class DbMesh final : public idl::glue::MeshApi {
 public:
  explicit DbMesh(std::shared_ptr<MeshInstance> instance) : instance_(std::move(instance)) {}
  /// Waits for a batch of its streams being applied (it runs on this object).
  ~DbMesh() override { instance_->finish_batch(); }
  DbMesh(const DbMesh&) = delete;
  DbMesh& operator=(const DbMesh&) = delete;
  MeshInstance& instance() { return *instance_; }

  // the instance
  std::uint64_t getRootSet() override;
  std::int32_t getGeometricDimension() override;
  void load(std::uint64_t set, std::string_view name, std::string_view options) override;
  void save(std::uint64_t set, std::string_view name, std::string_view options) override;

  // counts and entities
  std::int32_t getNumOfType(std::uint64_t set, EntityType type) override;
  std::int32_t getNumOfTopo(std::uint64_t set, EntityTopology topo) override;
  void getEntities(std::uint64_t set, EntityType type, EntityTopology topo, std::vector<std::uint64_t>& entities) override;
  EntityType getEntType(std::uint64_t entity) override;
  EntityTopology getEntTopo(std::uint64_t entity) override;
  void getEntArrType(std::span<const std::uint64_t> entities, std::vector<EntityType>& types) override;

  // iterators
  std::uint64_t initEntIter(std::uint64_t set, EntityType type, EntityTopology topo) override;
  void getNextEntIter(std::uint64_t iterator, std::uint64_t& entity, bool& hasData) override;
  void resetEntIter(std::uint64_t iterator) override;
  void endEntIter(std::uint64_t iterator) override;

  // adjacency and coordinates
  void getEntAdj(std::uint64_t entity, EntityType typeRequested, std::vector<std::uint64_t>& adjacent) override;
  void getEntArrAdj(std::span<const std::uint64_t> entities, EntityType typeRequested,
                    std::vector<std::uint64_t>& adjacent, std::vector<std::int32_t>& offsets) override;
  void getVtxCoord(std::uint64_t vertex, double& x, double& y, double& z) override;
  void getVtxArrCoords(std::span<const std::uint64_t> vertices, StorageOrder order, std::vector<double>& coords) override;

  // creation and deletion
  std::uint64_t createVtx(double x, double y, double z) override;
  void createVtxArr(StorageOrder order, std::span<const double> coords, std::vector<std::uint64_t>& vertices) override;
  void createEnt(EntityTopology topo, std::span<const std::uint64_t> lowerOrderEntities, std::uint64_t& entity,
                 CreationStatus& status) override;
  void createEntArr(EntityTopology topo, std::span<const std::uint64_t> lowerOrderEntities,
                    std::vector<std::uint64_t>& entities, std::vector<CreationStatus>& statuses) override;
  void deleteEnt(std::uint64_t entity) override;
  void deleteEntArr(std::span<const std::uint64_t> entities) override;

  // entity sets
  std::uint64_t createEntSet(bool isList) override;
  void destroyEntSet(std::uint64_t set) override;
  void addEntToSet(std::uint64_t entity, std::uint64_t set) override;
  void addEntArrToSet(std::span<const std::uint64_t> entities, std::uint64_t set) override;
  void rmvEntFromSet(std::uint64_t entity, std::uint64_t set) override;
  void rmvEntArrFromSet(std::span<const std::uint64_t> entities, std::uint64_t set) override;
  bool isEntContained(std::uint64_t containingSet, std::uint64_t entity) override;
  void isEntArrContained(std::uint64_t containingSet, std::span<const std::uint64_t> entities,
                         std::vector<std::int32_t>& contained) override;

  // tags
  std::uint64_t createTag(std::string_view name, std::int32_t size, TagValueType type) override;
  void destroyTag(std::uint64_t tag, bool forced) override;
  std::uint64_t getTagHandle(std::string_view name) override;
  TagValueType getTagType(std::uint64_t tag) override;
  void setIntData(std::uint64_t entity, std::uint64_t tag, std::int32_t value) override;
  std::int32_t getIntData(std::uint64_t entity, std::uint64_t tag) override;
  void setIntArrData(std::span<const std::uint64_t> entities, std::uint64_t tag,
                     std::span<const std::int32_t> values) override;
  void getIntArrData(std::span<const std::uint64_t> entities, std::uint64_t tag, std::vector<std::int32_t>& values) override;
  void setDblData(std::uint64_t entity, std::uint64_t tag, double value) override;
  double getDblData(std::uint64_t entity, std::uint64_t tag) override;
  void setEHData(std::uint64_t entity, std::uint64_t tag, std::uint64_t value) override;
  std::uint64_t getEHData(std::uint64_t entity, std::uint64_t tag) override;
  void setData(std::uint64_t entity, std::uint64_t tag, std::span<const std::byte> value) override;
  void getData(std::uint64_t entity, std::uint64_t tag, std::vector<std::byte>& value) override;
  void rmvTag(std::uint64_t entity, std::uint64_t tag) override;
  void getAllTags(std::uint64_t entity, std::vector<std::uint64_t>& tags) override;

  // cavity replacement
  void replaceCavities(std::uint64_t set, std::uint64_t tag, std::span<const std::uint64_t> oldCells,
                       std::span<const std::uint32_t> oldMade, std::span<const std::int32_t> oldOffsets,
                       std::span<const std::uint64_t> newVertices, std::span<const std::int32_t> newOffsets,
                       std::span<const std::uint64_t> newBoundaries, std::vector<std::uint64_t>& cells,
                       std::vector<std::uint64_t>& cellFacets) override;
  std::uint64_t openCavityStream(std::uint64_t set, std::uint64_t tag) override;
  void streamCavities(std::uint64_t stream, std::span<const std::uint64_t> oldCells,
                      std::span<const std::uint32_t> oldMade, std::span<const std::int32_t> oldOffsets,
                      std::span<const std::uint64_t> newVertices, std::span<const std::int32_t> newOffsets,
                      std::span<const std::uint64_t> newBoundaries) override;
  void collectCavities(std::uint64_t stream, std::vector<std::uint64_t>& cells,
                       std::vector<std::uint64_t>& cellFacets) override;
  void closeCavityStream(std::uint64_t stream) override;

 private:
  using Cavities = CavityLists;  // replaceCavities' parameters
  /// Applies the cavities in order, each checked whole first. The cells made, and their
  /// facets, are appended to cells and cellFacets; oldMade j > 0 names cells[j - 1].
  void apply_cavities(std::uint64_t set, std::uint64_t tag, const Cavities& cavities, std::vector<std::uint64_t>& cells,
                      std::vector<std::uint64_t>& cellFacets, const char* call);
  /// A streamed batch, the caller's Cavities copied.
  struct CavityBatch {
    std::vector<std::uint64_t> oldCells;
    std::vector<std::uint32_t> oldMade;
    std::vector<std::int32_t> oldOffsets;
    std::vector<std::uint64_t> newVertices;
    std::vector<std::int32_t> newOffsets;
    std::vector<std::uint64_t> newBoundaries;
    explicit CavityBatch(const Cavities& in);
    Cavities spans() const { return {oldCells, oldMade, oldOffsets, newVertices, newOffsets, newBoundaries}; }
  };
  /// Applies batch `number` of the stream (on the instance's thread, or at once on a server's);
  /// a failure is kept in s.
  void apply_batch(CavityStream& s, std::uint64_t stream, std::size_t number, const Cavities& batch) noexcept;
  /// The open stream (after the batch being applied, if any, is done).
  CavityStream& cavity_stream(std::uint64_t stream, const char* call);

  db::MeshDb& db() { return instance_->db(); }
  db::Handle live_set(std::uint64_t set, const char* call);
  db::Handle live_entity(std::uint64_t entity, const char* call);
  /// An entity or a set (tags may be on either).
  db::Handle tag_owner(std::uint64_t owner, const char* call);
  db::EntityIterator& iterator(std::uint64_t handle, const char* call);
  /// The set's entities of the type and topology, in iteration order.
  std::vector<db::Handle> entities_of(db::Handle set, EntityType type, EntityTopology topo, const char* call);
  void set_value(std::uint64_t entity, std::uint64_t tag, db::TagType type, std::span<const std::byte> bytes,
                 const char* call);
  std::span<const std::byte> value_of(std::uint64_t entity, std::uint64_t tag, db::TagType type, const char* call);

  std::shared_ptr<MeshInstance> instance_;
};

}  // namespace meshswap::api
