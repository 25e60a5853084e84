#pragma once
// CgalMeshApi<Entities>: the Mesh interface over a mesh in CGAL's database, 2D
// (cgal_entities_2.hpp) or 3D (cgal_entities_3.hpp); what it offers: cgal_idl.hpp. Its state,
// a CgalInstance, is shared with the Model and Relations interfaces of the same mesh.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "api/cavity_lists.hpp"
#include "cgal_handles.hpp"
#include "io/mesh_data.hpp"
#include "mesh.glue.hpp"
#include "runtime/api_error.hpp"

namespace meshswap::cgal {

using idl::CreationStatus;
using idl::EntityTopology;
using idl::EntityType;
using idl::StorageOrder;
using idl::TagValueType;

/// One mesh on CGAL: empty until Mesh.load; the iterators and cavity streams of its clients.
template <typename Entities>
struct CgalInstance {
  std::unique_ptr<Entities> entities;
  /// An iterator's entities, listed when it starts (it survives their deletion: the dead
  /// are skipped).
  struct Iterator {
    std::vector<Id> items;
    std::size_t next = 0;
  };
  std::unordered_map<Id, Iterator> iterators;
  /// A cavity stream: the cells it has made since its last collectCavities and their facets;
  /// its failure, once one cavity failed.
  struct Stream {
    std::vector<Id> cells, facets;
    std::optional<glue::ApiError> failure;
  };
  std::unordered_map<Id, Stream> streams;
  Id handles_given = 0;  // iterators and streams

  /// The mesh, or a DbError(failure) naming `call` while nothing is loaded.
  Entities& loaded(const char* call);
};

template <typename Entities>
class CgalMeshApi final : public idl::glue::MeshApi {
 public:
  explicit CgalMeshApi(std::shared_ptr<CgalInstance<Entities>> instance) : instance_(std::move(instance)) {}

  Id getRootSet() override { return kRootSet; }
  std::int32_t getGeometricDimension() override { return Entities::kDim; }
  void load(Id set, std::string_view name, std::string_view options) override;
  void save(Id set, std::string_view name, std::string_view options) override;

  std::int32_t getNumOfType(Id set, EntityType type) override;
  std::int32_t getNumOfTopo(Id set, EntityTopology topo) override;
  void getEntities(Id set, EntityType type, EntityTopology topo, std::vector<Id>& entities) override;
  EntityType getEntType(Id entity) override;
  EntityTopology getEntTopo(Id entity) override;
  void getEntArrType(std::span<const Id> entities, std::vector<EntityType>& types) override;

  Id initEntIter(Id set, EntityType type, EntityTopology topo) override;
  void getNextEntIter(Id iterator, Id& entity, bool& hasData) override;
  void resetEntIter(Id iterator) override;
  void endEntIter(Id iterator) override;

  void getEntAdj(Id entity, EntityType typeRequested, std::vector<Id>& adjacent) override;
  void getEntArrAdj(std::span<const Id> entities, EntityType typeRequested, std::vector<Id>& adjacent,
                    std::vector<std::int32_t>& offsets) override;
  void getVtxCoord(Id vertex, double& x, double& y, double& z) override;
  void getVtxArrCoords(std::span<const Id> vertices, StorageOrder order, std::vector<double>& coords) override;

  Id createVtx(double, double, double) override { not_offered("createVtx"); }
  void createVtxArr(StorageOrder, std::span<const double>, std::vector<Id>&) override { not_offered("createVtxArr"); }
  void createEnt(EntityTopology, std::span<const Id>, Id&, CreationStatus&) override { not_offered("createEnt"); }
  void createEntArr(EntityTopology, std::span<const Id>, std::vector<Id>&, std::vector<CreationStatus>&) override {
    not_offered("createEntArr");
  }
  void deleteEnt(Id) override { not_offered("deleteEnt"); }
  void deleteEntArr(std::span<const Id>) override { not_offered("deleteEntArr"); }

  Id createEntSet(bool) override { no_sets("createEntSet"); }
  void destroyEntSet(Id) override { no_sets("destroyEntSet"); }
  void addEntToSet(Id, Id) override { no_sets("addEntToSet"); }
  void addEntArrToSet(std::span<const Id>, Id) override { no_sets("addEntArrToSet"); }
  void rmvEntFromSet(Id, Id) override { no_sets("rmvEntFromSet"); }
  void rmvEntArrFromSet(std::span<const Id>, Id) override { no_sets("rmvEntArrFromSet"); }
  bool isEntContained(Id containingSet, Id entity) override;
  void isEntArrContained(Id containingSet, std::span<const Id> entities, std::vector<std::int32_t>& contained) override;

  Id createTag(std::string_view, std::int32_t, TagValueType) override { no_tags("createTag"); }
  void destroyTag(Id, bool) override { no_tags("destroyTag"); }
  Id getTagHandle(std::string_view name) override;
  TagValueType getTagType(Id) override { no_tags("getTagType"); }
  void setIntData(Id, Id, std::int32_t) override { no_tags("setIntData"); }
  std::int32_t getIntData(Id, Id) override { no_tags("getIntData"); }
  void setIntArrData(std::span<const Id>, Id, std::span<const std::int32_t>) override { no_tags("setIntArrData"); }
  void getIntArrData(std::span<const Id>, Id, std::vector<std::int32_t>&) override { no_tags("getIntArrData"); }
  void setDblData(Id, Id, double) override { no_tags("setDblData"); }
  double getDblData(Id, Id) override { no_tags("getDblData"); }
  void setEHData(Id, Id, Id) override { no_tags("setEHData"); }
  Id getEHData(Id, Id) override { no_tags("getEHData"); }
  void setData(Id, Id, std::span<const std::byte>) override { no_tags("setData"); }
  void getData(Id, Id, std::vector<std::byte>&) override { no_tags("getData"); }
  void rmvTag(Id, Id) override { no_tags("rmvTag"); }
  void getAllTags(Id entity, std::vector<Id>& tags) override;

  void replaceCavities(Id set, Id tag, std::span<const Id> oldCells, std::span<const std::uint32_t> oldMade,
                       std::span<const std::int32_t> oldOffsets, std::span<const Id> newVertices,
                       std::span<const std::int32_t> newOffsets, std::span<const Id> newBoundaries,
                       std::vector<Id>& cells, std::vector<Id>& cellFacets) override;
  Id openCavityStream(Id set, Id tag) override;
  void streamCavities(Id stream, std::span<const Id> oldCells, std::span<const std::uint32_t> oldMade,
                      std::span<const std::int32_t> oldOffsets, std::span<const Id> newVertices,
                      std::span<const std::int32_t> newOffsets, std::span<const Id> newBoundaries) override;
  void collectCavities(Id stream, std::vector<Id>& cells, std::vector<Id>& cellFacets) override;
  void closeCavityStream(Id stream) override;

  using Cavities = api::CavityLists;  // replaceCavities' parameters

 private:
  [[noreturn]] static void not_offered(const char* call);
  [[noreturn]] static void no_sets(const char* call);
  [[noreturn]] static void no_tags(const char* call);
  Entities& mesh(const char* call) { return instance_->loaded(call); }
  /// The set must be the root set (the only one this database has).
  static void root_only(Id set, const char* call);
  std::vector<Id> entities_of(EntityType type, EntityTopology topo, const char* call);
  /// The dimension of a live entity (a DbError naming `call` for any other handle).
  int live_dimension(Id entity, const char* call);
  /// Applies the cavities, each checked whole first; the cells made and their facets are
  /// appended to cells and facets, where oldMade j > 0 names cells[j - 1].
  void apply_cavities(const Cavities& cavities, std::vector<Id>& cells, std::vector<Id>& facets, const char* call);
  typename CgalInstance<Entities>::Stream& stream_of(Id stream, const char* call);

  std::shared_ptr<CgalInstance<Entities>> instance_;
};

}  // namespace meshswap::cgal
