// CgalMeshApi3: the instance, entities, iterators, adjacency and coordinates.
#include "cgal_mesh_api_3.hpp"

#include <array>
#include <filesystem>
#include <iterator>
#include <utility>

#include "db/error.hpp"
#include "io/mesh_io.hpp"

namespace meshswap::cgal {

using db::DbError;
using db::ErrorCode;
using Id = CgalMeshApi3::Id;
using Kind = CgalEntities3::Kind;

CgalEntities3& CgalInstance3::loaded(const char* call) {
  if (!entities) throw DbError(ErrorCode::failure, call, "no mesh loaded (Mesh.load first)");
  return *entities;
}

void CgalMeshApi3::not_offered(const char* call) {
  throw DbError(ErrorCode::not_supported, call,
                "the CGAL database changes its cells by whole cavities only (replaceCavities, the cavity streams), "
                "so that its triangulation is valid between any two calls");
}

void CgalMeshApi3::no_sets(const char* call) {
  throw DbError(ErrorCode::not_supported, call, "the CGAL database has one entity set, the root set");
}

void CgalMeshApi3::no_tags(const char* call) { throw DbError(ErrorCode::not_supported, call, "the CGAL database holds no tags"); }

void CgalMeshApi3::root_only(Id set, const char* call) {
  if (set != CgalEntities3::kRootSet)
    throw DbError(ErrorCode::invalid_entityset_handle, call,
                  "set " + std::to_string(set) + " is not the root set (the only set of the CGAL database)");
}

// ---- the instance -----------------------------------------------------------------------------

void CgalMeshApi3::load(Id set, std::string_view name, std::string_view options) {
  const char* call = "load";
  root_only(set, call);
  if (!options.empty()) throw DbError(ErrorCode::not_supported, call, "options '" + std::string(options) + "'");
  if (instance_->entities) throw DbError(ErrorCode::mesh_already_loaded, call, "the mesh is not empty");
  const std::string file(name);
  io::MeshData data;
  try {
    data = io::read_mesh(file);
  } catch (const io::MeshFileError& e) {
    throw DbError(std::filesystem::exists(file) ? ErrorCode::failure : ErrorCode::file_not_found, call, e.what());
  }
  if (data.dim != 3)
    throw DbError(ErrorCode::not_supported, call,
                  file + ": a " + std::to_string(data.dim) + "D mesh (the CGAL database serves 3D meshes over the IDL)");
  try {
    instance_->entities = std::make_unique<CgalEntities3>(data);
  } catch (const std::invalid_argument& e) {
    throw DbError(ErrorCode::failure, call, file + ": CGAL: " + e.what());
  }
  instance_->iterators.clear();
  instance_->streams.clear();
}

void CgalMeshApi3::save(Id set, std::string_view name, std::string_view options) {
  const char* call = "save";
  root_only(set, call);
  io::OutputFormat format = io::OutputFormat::by_extension;
  if (!options.empty()) {
    constexpr std::string_view prefix = "format=";
    const auto f = options.starts_with(prefix) ? io::parse_output_format(options.substr(prefix.size())) : std::nullopt;
    if (!f) throw DbError(ErrorCode::not_supported, call, "options '" + std::string(options) + "'");
    format = *f;
  }
  const CgalMesh3& m = mesh(call).mesh();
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

/// Which dimensions (0..3) a query of this type and topology asks for.
std::array<bool, 4> dims_asked(EntityType type, EntityTopology topo, const char* call) {
  std::array<bool, 4> by_type{true, true, true, true}, by_topo{true, true, true, true};
  if (type != EntityType::ALL_TYPES) {
    by_type = {};
    by_type[static_cast<std::size_t>(type)] = true;
  }
  if (topo != EntityTopology::ALL_TOPOLOGIES) {
    by_topo = {};
    constexpr std::array<EntityTopology, 4> simplex{EntityTopology::POINT, EntityTopology::LINE_SEGMENT,
                                                    EntityTopology::TRIANGLE, EntityTopology::TETRAHEDRON};
    for (std::size_t d = 0; d < 4; ++d) by_topo[d] = topo == simplex[d];
  }
  std::array<bool, 4> out{};
  bool any_topo = false;
  for (std::size_t d = 0; d < 4; ++d) {
    out[d] = by_type[d] && by_topo[d];
    any_topo = any_topo || by_topo[d];
  }
  if (type != EntityType::ALL_TYPES && any_topo && !out[static_cast<std::size_t>(type)])
    throw DbError(ErrorCode::bad_type_and_topo, call, "the topology is not of the type");
  return out;
}

EntityType type_of(Kind k, Id h, const char* call) {
  switch (k) {
    case Kind::vertex: return EntityType::VERTEX;
    case Kind::facet: return EntityType::FACE;
    case Kind::cell: return EntityType::REGION;
    default: throw DbError(ErrorCode::invalid_entity_handle, call, "no entity with handle " + std::to_string(h));
  }
}

}  // namespace

std::vector<Id> CgalMeshApi3::entities_of(EntityType type, EntityTopology topo, const char* call) {
  const auto dims = dims_asked(type, topo, call);
  CgalEntities3& m = mesh(call);
  std::vector<Id> out;
  if (dims[0]) out = m.vertices();
  if (dims[2]) {
    const auto f = m.facets();
    out.insert(out.end(), f.begin(), f.end());
  }
  if (dims[3]) {
    const auto c = m.cells();
    out.insert(out.end(), c.begin(), c.end());
  }
  return out;
}

std::int32_t CgalMeshApi3::getNumOfType(Id set, EntityType type) {
  root_only(set, "getNumOfType");
  return static_cast<std::int32_t>(entities_of(type, EntityTopology::ALL_TOPOLOGIES, "getNumOfType").size());
}

std::int32_t CgalMeshApi3::getNumOfTopo(Id set, EntityTopology topo) {
  root_only(set, "getNumOfTopo");
  return static_cast<std::int32_t>(entities_of(EntityType::ALL_TYPES, topo, "getNumOfTopo").size());
}

void CgalMeshApi3::getEntities(Id set, EntityType type, EntityTopology topo, std::vector<Id>& entities) {
  root_only(set, "getEntities");
  entities = entities_of(type, topo, "getEntities");
}

EntityType CgalMeshApi3::getEntType(Id entity) {
  if (!mesh("getEntType").is_live(entity))
    throw DbError(ErrorCode::invalid_entity_handle, "getEntType", "no live entity with handle " + std::to_string(entity));
  return type_of(CgalEntities3::kind_of(entity), entity, "getEntType");
}

EntityTopology CgalMeshApi3::getEntTopo(Id entity) {
  constexpr EntityTopology by_type[] = {EntityTopology::POINT, EntityTopology::LINE_SEGMENT, EntityTopology::TRIANGLE,
                                        EntityTopology::TETRAHEDRON};
  return by_type[static_cast<int>(getEntType(entity))];
}

void CgalMeshApi3::getEntArrType(std::span<const Id> entities, std::vector<EntityType>& types) {
  types.clear();
  for (const Id e : entities) types.push_back(getEntType(e));
}

// ---- iterators ----------------------------------------------------------------------------------

Id CgalMeshApi3::initEntIter(Id set, EntityType type, EntityTopology topo) {
  root_only(set, "initEntIter");
  const Id handle = (Id{5} << 56) | ++instance_->handles_given;
  instance_->iterators[handle].items = entities_of(type, topo, "initEntIter");
  return handle;
}

void CgalMeshApi3::getNextEntIter(Id iterator, Id& entity, bool& hasData) {
  const auto it = instance_->iterators.find(iterator);
  if (it == instance_->iterators.end())
    throw DbError(ErrorCode::invalid_iterator_handle, "getNextEntIter", "no iterator " + std::to_string(iterator));
  auto& [items, next] = it->second;
  CgalEntities3& m = mesh("getNextEntIter");
  while (next < items.size() && !m.is_live(items[next])) ++next;  // deleted since it started
  hasData = next < items.size();
  entity = hasData ? items[next++] : 0;
}

void CgalMeshApi3::resetEntIter(Id iterator) {
  const auto it = instance_->iterators.find(iterator);
  if (it == instance_->iterators.end())
    throw DbError(ErrorCode::invalid_iterator_handle, "resetEntIter", "no iterator " + std::to_string(iterator));
  it->second.next = 0;
}

void CgalMeshApi3::endEntIter(Id iterator) {
  if (instance_->iterators.erase(iterator) == 0)
    throw DbError(ErrorCode::invalid_iterator_handle, "endEntIter", "no iterator " + std::to_string(iterator));
}

// ---- adjacency and coordinates ------------------------------------------------------------------

namespace {

using Cell = CgalEntities3::Cell;
using Face = CgalEntities3::Face;
using Vertex = CgalEntities3::Vertex;

std::uint32_t place(const Vertex& v) { return static_cast<std::uint32_t>(v->time_stamp() - 1); }

/// Whether the facet's vertices in rising input place face out of cell c (positively
/// oriented, CGAL's: the facet opposite vertex i, its other vertices in rising local order,
/// faces out of c when i is even), so that a facet's two cells see it from opposite sides.
bool faces_out_of(const Cell& c, const Face& f) {
  int i = 0;
  while (c->vertex(i) == f.v[0] || c->vertex(i) == f.v[1] || c->vertex(i) == f.v[2]) ++i;
  std::array<std::uint32_t, 3> local{};
  for (int j = 0, n = 0; j < 4; ++j)
    if (j != i) local[static_cast<std::size_t>(n++)] = place(c->vertex(j));
  const int inversions = (local[0] > local[1]) + (local[0] > local[2]) + (local[1] > local[2]);
  return (i % 2 == 0) != (inversions % 2 == 1);
}

}  // namespace

// A cell: its vertices (CGAL's order, positive) and facets (facet i opposite vertex i). A
// facet: its vertices in rising input place, or the reverse when its one cell sees them so
// inside, and its cells, the one it faces out of first. A vertex: the cells around it.
void CgalMeshApi3::adjacent_of(Id entity, EntityType type, std::vector<Id>& out, const char* call) {
  CgalEntities3& m = mesh(call);
  const auto unsupported = [&] {
    throw DbError(ErrorCode::not_supported, call, "this adjacency of entity " + std::to_string(entity));
  };
  switch (CgalEntities3::kind_of(entity)) {
    case Kind::cell: {
      const Cell c = m.cell(entity, call);
      if (type == EntityType::VERTEX) {
        for (const Vertex& v : m.view().cell_vertices(c)) out.push_back(m.vertex_id(v));
      } else if (type == EntityType::FACE) {
        for (const Face& f : m.view().cell_faces(c)) out.push_back(m.facet_id(f));
      } else {
        unsupported();
      }
      return;
    }
    case Kind::facet: {
      const Face f = m.facet(entity, call);
      std::array<Cell, 2> cells = m.view().face_cells(f);
      if (!m.view().is_cell(cells[0])) std::swap(cells[0], cells[1]);
      const bool one_cell = !m.view().is_cell(cells[1]);
      if (!one_cell && !faces_out_of(cells[0], f)) std::swap(cells[0], cells[1]);
      if (type == EntityType::VERTEX) {
        std::array<Vertex, 3> v = f.v;
        std::sort(v.begin(), v.end(), [](const Vertex& a, const Vertex& b) { return place(a) < place(b); });
        if (one_cell && !faces_out_of(cells[0], f)) std::swap(v[1], v[2]);
        for (const Vertex& x : v) out.push_back(m.vertex_id(x));
      } else if (type == EntityType::REGION) {
        for (const Cell& c : cells)
          if (m.view().is_cell(c)) out.push_back(m.cell_id(c));
      } else {
        unsupported();
      }
      return;
    }
    case Kind::vertex: {
      const Vertex v = m.vertex(entity, call);
      if (type != EntityType::REGION) unsupported();
      std::vector<Cell> around;
      m.mesh().c3t3.triangulation().incident_cells(v, std::back_inserter(around));
      for (const Cell& c : around)
        if (m.mesh().c3t3.is_in_complex(c)) out.push_back(m.cell_id(c));
      return;
    }
    default: throw DbError(ErrorCode::invalid_entity_handle, call, "no entity with handle " + std::to_string(entity));
  }
}

void CgalMeshApi3::getEntAdj(Id entity, EntityType typeRequested, std::vector<Id>& adjacent) {
  adjacent.clear();
  adjacent_of(entity, typeRequested, adjacent, "getEntAdj");
}

void CgalMeshApi3::getEntArrAdj(std::span<const Id> entities, EntityType typeRequested, std::vector<Id>& adjacent,
                                std::vector<std::int32_t>& offsets) {
  adjacent.clear();
  offsets.assign(1, 0);
  for (const Id e : entities) {
    adjacent_of(e, typeRequested, adjacent, "getEntArrAdj");
    offsets.push_back(static_cast<std::int32_t>(adjacent.size()));
  }
}

void CgalMeshApi3::getVtxCoord(Id vertex, double& x, double& y, double& z) {
  CgalEntities3& m = mesh("getVtxCoord");
  const auto p = m.view().coords(m.vertex(vertex, "getVtxCoord"));
  x = p[0], y = p[1], z = p[2];
}

void CgalMeshApi3::getVtxArrCoords(std::span<const Id> vertices, StorageOrder order, std::vector<double>& coords) {
  CgalEntities3& m = mesh("getVtxArrCoords");
  const std::size_t n = vertices.size();
  coords.assign(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto p = m.view().coords(m.vertex(vertices[i], "getVtxArrCoords"));
    for (std::size_t k = 0; k < 3; ++k) coords[order == StorageOrder::INTERLEAVED ? 3 * i + k : k * n + i] = p[k];
  }
}

// ---- the root set, the only set; no tags ----------------------------------------------------

bool CgalMeshApi3::isEntContained(Id containingSet, Id entity) {
  root_only(containingSet, "isEntContained");
  return mesh("isEntContained").is_live(entity);
}

void CgalMeshApi3::isEntArrContained(Id containingSet, std::span<const Id> entities,
                                     std::vector<std::int32_t>& contained) {
  contained.clear();
  for (const Id e : entities) contained.push_back(isEntContained(containingSet, e) ? 1 : 0);
}

Id CgalMeshApi3::getTagHandle(std::string_view name) {
  throw DbError(ErrorCode::tag_not_found, "getTagHandle", "no tag '" + std::string(name) + "' (the CGAL database holds no tags)");
}

void CgalMeshApi3::getAllTags(Id entity, std::vector<Id>& tags) {
  if (!mesh("getAllTags").is_live(entity))
    throw DbError(ErrorCode::invalid_entity_handle, "getAllTags", "no live entity with handle " + std::to_string(entity));
  tags.clear();
}

}  // namespace meshswap::cgal
