// CgalMeshApi: the instance, entities, iterators, adjacency and coordinates, in 2D and 3D.
#include "cgal_mesh_api.hpp"

#include <array>
#include <utility>

#include "cgal_entities_2.hpp"
#include "api/idl_types.hpp"
#include "api/mesh_file.hpp"
#include "cgal_entities_3.hpp"
#include "db/error.hpp"
#include "io/mesh_io.hpp"

namespace meshswap::cgal {

using db::DbError;
using db::ErrorCode;

void no_such(const char* what, Id h, const char* call) {
  throw DbError(ErrorCode::invalid_entity_handle, call,
                std::string("no live ") + what + " with handle " + std::to_string(h) + " in the CGAL mesh");
}

template <typename Entities>
Entities& CgalInstance<Entities>::loaded(const char* call) {
  if (!entities) throw DbError(ErrorCode::failure, call, "no mesh loaded (Mesh.load first)");
  return *entities;
}

template <typename Entities>
void CgalMeshApi<Entities>::not_offered(const char* call) {
  throw DbError(ErrorCode::not_supported, call,
                "the CGAL database changes its cells by whole cavities only (replaceCavities, the cavity streams), "
                "so that its triangulation is valid between any two calls");
}

template <typename Entities>
void CgalMeshApi<Entities>::no_sets(const char* call) {
  throw DbError(ErrorCode::not_supported, call, "the CGAL database has one entity set, the root set");
}

template <typename Entities>
void CgalMeshApi<Entities>::no_tags(const char* call) { throw DbError(ErrorCode::not_supported, call, "the CGAL database holds no tags"); }

template <typename Entities>
void CgalMeshApi<Entities>::root_only(Id set, const char* call) {
  if (set != kRootSet)
    throw DbError(ErrorCode::invalid_entityset_handle, call,
                  "set " + std::to_string(set) + " is not the root set (the only set of the CGAL database)");
}

// ---- the instance -----------------------------------------------------------------------------

template <typename Entities>
void CgalMeshApi<Entities>::load(Id set, std::string_view name, std::string_view options) {
  const char* call = "load";
  root_only(set, call);
  if (!options.empty()) throw DbError(ErrorCode::not_supported, call, "options '" + std::string(options) + "'");
  if (instance_->entities) throw DbError(ErrorCode::mesh_already_loaded, call, "the mesh is not empty");
  const std::string file(name);
  io::MeshData data;
  try {
    data = io::read_mesh(file);
  } catch (const io::MeshFileError& e) {
    api::throw_load_failure(file, e, call);
  }
  if (data.dim != Entities::kDim)
    throw DbError(ErrorCode::not_supported, call,
                  file + ": a " + std::to_string(data.dim) + "D mesh, not " + std::to_string(Entities::kDim) + "D");
  try {
    instance_->entities = std::make_unique<Entities>(data);
  } catch (const std::invalid_argument& e) {
    throw DbError(ErrorCode::failure, call, file + ": CGAL: " + e.what());
  }
  instance_->iterators.clear();
  instance_->streams.clear();
}

template <typename Entities>
void CgalMeshApi<Entities>::save(Id set, std::string_view name, std::string_view options) {
  const char* call = "save";
  root_only(set, call);
  const io::OutputFormat format = api::save_format(options, call);
  const auto& m = mesh(call).mesh();
  // Never a file of a mesh CGAL itself finds broken.
  if (const std::string fault = validity_fault(m); !fault.empty())
    throw DbError(ErrorCode::failure, call, "the CGAL mesh is not valid: " + fault);
  try {
    io::write_mesh(to_mesh_data(m), std::string(name), format);
  } catch (const io::MeshFileError& e) {
    throw DbError(ErrorCode::file_write_error, call, e.what());
  }
}

// ---- counts and entities ----------------------------------------------------------------------

namespace {

/// Which dimensions (0..3) a query of this type and topology asks for (api::to_db checks the
/// values, as on meshswap's database).
std::array<bool, 4> dims_asked(EntityType type, EntityTopology topo, const char* call) {
  const auto t = api::to_db(type, call);
  const auto p = api::to_db(topo, call);
  std::array<bool, 4> out{};
  for (int d = 0; d < 4; ++d)
    out[static_cast<std::size_t>(d)] = (!t || *t == db::type_of_dimension(d)) && (!p || *p == db::simplex_topology(d));
  return out;
}

/// The dimension of an entity of this kind in a mesh of dimension dim.
int dimension_of(Kind k, int dim, Id h, const char* call) {
  switch (k) {
    case Kind::vertex: return 0;
    case Kind::facet: return dim - 1;
    case Kind::cell: return dim;
    default: throw DbError(ErrorCode::invalid_entity_handle, call, "no entity with handle " + std::to_string(h));
  }
}

}  // namespace

template <typename Entities>
std::vector<Id> CgalMeshApi<Entities>::entities_of(EntityType type, EntityTopology topo, const char* call) {
  const auto dims = dims_asked(type, topo, call);
  Entities& m = mesh(call);
  std::vector<Id> out;
  constexpr int dim = Entities::kDim;
  if (dims[0]) out = m.vertices();
  if (dims[dim - 1]) {
    const auto f = m.facets();
    out.insert(out.end(), f.begin(), f.end());
  }
  if (dims[dim]) {
    const auto c = m.cells();
    out.insert(out.end(), c.begin(), c.end());
  }
  return out;
}

template <typename Entities>
std::int32_t CgalMeshApi<Entities>::getNumOfType(Id set, EntityType type) {
  root_only(set, "getNumOfType");
  return static_cast<std::int32_t>(entities_of(type, EntityTopology::ALL_TOPOLOGIES, "getNumOfType").size());
}

template <typename Entities>
std::int32_t CgalMeshApi<Entities>::getNumOfTopo(Id set, EntityTopology topo) {
  root_only(set, "getNumOfTopo");
  return static_cast<std::int32_t>(entities_of(EntityType::ALL_TYPES, topo, "getNumOfTopo").size());
}

template <typename Entities>
void CgalMeshApi<Entities>::getEntities(Id set, EntityType type, EntityTopology topo, std::vector<Id>& entities) {
  root_only(set, "getEntities");
  entities = entities_of(type, topo, "getEntities");
}

template <typename Entities>
int CgalMeshApi<Entities>::live_dimension(Id entity, const char* call) {
  if (!mesh(call).is_live(entity))
    throw DbError(ErrorCode::invalid_entity_handle, call, "no live entity with handle " + std::to_string(entity));
  return dimension_of(kind_of(entity), Entities::kDim, entity, call);
}

template <typename Entities>
EntityType CgalMeshApi<Entities>::getEntType(Id entity) {
  return api::to_idl(db::type_of_dimension(live_dimension(entity, "getEntType")));
}

template <typename Entities>
EntityTopology CgalMeshApi<Entities>::getEntTopo(Id entity) {
  return api::to_idl(db::simplex_topology(live_dimension(entity, "getEntTopo")));
}

template <typename Entities>
void CgalMeshApi<Entities>::getEntArrType(std::span<const Id> entities, std::vector<EntityType>& types) {
  types.clear();
  for (const Id e : entities) types.push_back(getEntType(e));
}

// ---- iterators ----------------------------------------------------------------------------------

template <typename Entities>
Id CgalMeshApi<Entities>::initEntIter(Id set, EntityType type, EntityTopology topo) {
  root_only(set, "initEntIter");
  const Id handle = tagged(Kind::iterator, instance_->handles_given++);
  instance_->iterators[handle].items = entities_of(type, topo, "initEntIter");
  return handle;
}

template <typename Entities>
void CgalMeshApi<Entities>::getNextEntIter(Id iterator, Id& entity, bool& hasData) {
  const auto it = instance_->iterators.find(iterator);
  if (it == instance_->iterators.end())
    throw DbError(ErrorCode::invalid_iterator_handle, "getNextEntIter", "no iterator " + std::to_string(iterator));
  auto& [items, next] = it->second;
  Entities& m = mesh("getNextEntIter");
  while (next < items.size() && !m.is_live(items[next])) ++next;  // deleted since it started
  hasData = next < items.size();
  entity = hasData ? items[next++] : 0;
}

template <typename Entities>
void CgalMeshApi<Entities>::resetEntIter(Id iterator) {
  const auto it = instance_->iterators.find(iterator);
  if (it == instance_->iterators.end())
    throw DbError(ErrorCode::invalid_iterator_handle, "resetEntIter", "no iterator " + std::to_string(iterator));
  it->second.next = 0;
}

template <typename Entities>
void CgalMeshApi<Entities>::endEntIter(Id iterator) {
  if (instance_->iterators.erase(iterator) == 0)
    throw DbError(ErrorCode::invalid_iterator_handle, "endEntIter", "no iterator " + std::to_string(iterator));
}

// ---- adjacency and coordinates ------------------------------------------------------------------

template <typename Entities>
void CgalMeshApi<Entities>::getEntAdj(Id entity, EntityType typeRequested, std::vector<Id>& adjacent) {
  adjacent.clear();
  mesh("getEntAdj").adjacent(entity, typeRequested, adjacent, "getEntAdj");
}

template <typename Entities>
void CgalMeshApi<Entities>::getEntArrAdj(std::span<const Id> entities, EntityType typeRequested, std::vector<Id>& adjacent,
                                std::vector<std::int32_t>& offsets) {
  adjacent.clear();
  offsets.assign(1, 0);
  for (const Id e : entities) {
    mesh("getEntArrAdj").adjacent(e, typeRequested, adjacent, "getEntArrAdj");
    offsets.push_back(static_cast<std::int32_t>(adjacent.size()));
  }
}

template <typename Entities>
void CgalMeshApi<Entities>::getVtxCoord(Id vertex, double& x, double& y, double& z) {
  Entities& m = mesh("getVtxCoord");
  const auto p = m.coords(m.vertex(vertex, "getVtxCoord"));
  x = p[0], y = p[1], z = p[2];
}

template <typename Entities>
void CgalMeshApi<Entities>::getVtxArrCoords(std::span<const Id> vertices, StorageOrder order, std::vector<double>& coords) {
  Entities& m = mesh("getVtxArrCoords");
  const std::size_t n = vertices.size();
  coords.assign(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto p = m.coords(m.vertex(vertices[i], "getVtxArrCoords"));
    for (std::size_t k = 0; k < 3; ++k) coords[order == StorageOrder::INTERLEAVED ? 3 * i + k : k * n + i] = p[k];
  }
}

// ---- the root set, the only set; no tags ----------------------------------------------------

template <typename Entities>
bool CgalMeshApi<Entities>::isEntContained(Id containingSet, Id entity) {
  root_only(containingSet, "isEntContained");
  return mesh("isEntContained").is_live(entity);
}

template <typename Entities>
void CgalMeshApi<Entities>::isEntArrContained(Id containingSet, std::span<const Id> entities,
                                     std::vector<std::int32_t>& contained) {
  contained.clear();
  for (const Id e : entities) contained.push_back(isEntContained(containingSet, e) ? 1 : 0);
}

template <typename Entities>
Id CgalMeshApi<Entities>::getTagHandle(std::string_view name) {
  throw DbError(ErrorCode::tag_not_found, "getTagHandle", "no tag '" + std::string(name) + "' (the CGAL database holds no tags)");
}

template <typename Entities>
void CgalMeshApi<Entities>::getAllTags(Id entity, std::vector<Id>& tags) {
  if (!mesh("getAllTags").is_live(entity))
    throw DbError(ErrorCode::invalid_entity_handle, "getAllTags", "no live entity with handle " + std::to_string(entity));
  tags.clear();
}

}  // namespace meshswap::cgal

#include "cgal_mesh_cavities.inl"

namespace meshswap::cgal {

template struct CgalInstance<CgalEntities2>;
template struct CgalInstance<CgalEntities3>;
template class CgalMeshApi<CgalEntities2>;
template class CgalMeshApi<CgalEntities3>;

}  // namespace meshswap::cgal
