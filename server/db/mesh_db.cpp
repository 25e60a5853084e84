#include "db/mesh_db.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <string>

#include "db/error.hpp"
#include "geometry/predicates.hpp"

namespace meshswap::db {
namespace {

std::string handle_text(Handle h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "handle 0x%016llx", static_cast<unsigned long long>(h.value));
  return buf;
}

}  // namespace

MeshDb::MeshDb(int dim)
    : dim_(dim), fslots_(type_of_dimension(dim - 1)), cslots_(type_of_dimension(dim)) {
  if (dim != 2 && dim != 3) throw DbError(ErrorCode::invalid_argument, "MeshDb", "dimension must be 2 or 3");
}

void MeshDb::throw_not_live(Handle h, const char* call) const {
  throw DbError(ErrorCode::invalid_entity_handle, call,
                handle_text(h) + " is not a live entity of this mesh (stale, deleted or foreign)");
}

std::uint32_t MeshDb::count(EntityType type) const {
  if (type == EntityType::vertex || type == facet_type() || type == cell_type()) return slots_of(type).live_count();
  return 0;
}

Topology MeshDb::topology(Handle h) const {
  check(h, "getEntTopo");
  return simplex_topology(type_dimension(h.kind()));
}

void MeshDb::check_classification(ModelIndex cls, const char* call) const {
  if (cls != kUnclassified && !model_.valid(cls)) {
    throw DbError(ErrorCode::invalid_argument, call, "no model entity with index " + std::to_string(cls));
  }
}

// ---- creation ---------------------------------------------------------------------------------

std::uint32_t MeshDb::new_vertex_slot(ModelIndex cls) {
  const std::uint32_t v = vslots_.allocate();
  if (v >= vcls_.size()) {
    if (xyz_.size() < 3 * (std::size_t{v} + 1)) xyz_.resize(3 * (std::size_t{v} + 1));  // taken over: already there
    vcls_.resize(v + 1);
    vcells_.resize(v + 1);
    vfacet_uses_.resize(v + 1);
  }
  vcls_[v] = cls;
  vcells_[v].clear();
  vfacet_uses_[v] = 0;
  return v;
}

std::uint32_t MeshDb::create_vertex_slot(const double* xyz, ModelIndex cls) {
  const std::uint32_t v = new_vertex_slot(cls);
  std::copy(xyz, xyz + 3, &xyz_[3 * std::size_t{v}]);
  return v;
}

void MeshDb::take_coordinates(swap::Coordinates xyz) {
  if (vslots_.size() != 0) throw DbError(ErrorCode::failure, "take_coordinates", "the database has vertices already");
  xyz_ = std::move(xyz);
}

std::uint32_t MeshDb::create_vertex_slot_in_place(ModelIndex cls) {
  if (xyz_.size() < 3 * (std::size_t{vslots_.size()} + 1))
    throw DbError(ErrorCode::invalid_argument, "create_vertex_slot_in_place", "no coordinates for vertex " + std::to_string(vslots_.size()));
  return new_vertex_slot(cls);
}

Handle MeshDb::create_vertex(const std::array<double, 3>& xyz, ModelIndex cls) {
  for (double c : xyz) {
    if (!std::isfinite(c)) throw DbError(ErrorCode::invalid_argument, "createVtx", "coordinate is not finite");
  }
  check_classification(cls, "createVtx");
  return vslots_.handle(create_vertex_slot(xyz.data(), cls));
}

std::array<double, 3> MeshDb::coords(Handle vertex) const {
  check(vertex, "getVtxCoord");
  if (vertex.kind() != EntityType::vertex) {
    throw DbError(ErrorCode::invalid_entity_type, "getVtxCoord", "entity is not a vertex");
  }
  const double* p = vertex_xyz(vertex.index());
  return {p[0], p[1], p[2]};
}

std::uint32_t MeshDb::find_facet(const std::uint32_t* vertices) const {
  if (!facet_index_current_ && cell_less_facets_ == 0) return find_facet_on_cells(vertices);
  return facet_index().find(FacetIndex::key_of(vertices, dim_));
}

// A facet on a cell is that cell's facet opposite the cell's one vertex not on it: so it is
// found among the cells of any of its vertices.
std::uint32_t MeshDb::find_facet_on_cells(const std::uint32_t* vertices) const {
  const auto on_facet = [&](std::uint32_t v) {
    for (int k = 0; k < dim_; ++k) {
      if (vertices[k] == v) return true;
    }
    return false;
  };
  for (std::uint32_t c : vcells_[vertices[0]]) {
    int off = -1, shared = 0;
    for (int i = 0; i <= dim_; ++i) {
      if (on_facet(cverts_[c][static_cast<std::size_t>(i)])) {
        ++shared;
      } else {
        off = i;
      }
    }
    if (shared == dim_) return cfacets_[c][static_cast<std::size_t>(off)];
  }
  return kNone;
}

void MeshDb::let_facet_index_lapse() {
  if (!facet_index_current_) return;
  facet_index_.clear();
  facet_index_current_ = false;
}

const FacetIndex& MeshDb::facet_index() const {
  if (!facet_index_current_) {
    facet_index_.reserve(fslots_.live_count());
    for (std::uint32_t f = 0; f < fverts_.size(); ++f) {
      if (!fslots_.live(f)) continue;
      // A second facet on the same vertices (never made by this class) stays out, so that
      // problems() reports it rather than an assertion stopping the rebuild.
      const FacetIndex::Key key = FacetIndex::key_of(fverts_[f].data(), dim_);
      if (facet_index_.find(key) == FacetIndex::kNotFound) facet_index_.insert(key, f);
    }
    facet_index_current_ = true;
  }
  return facet_index_;
}

std::pair<std::uint32_t, CreationStatus> MeshDb::create_facet_slot(const std::uint32_t* vertices, ModelIndex cls) {
  const FacetIndex::Key key = FacetIndex::key_of(vertices, dim_);
  if (std::uint32_t f = facet_index().find(key); f != FacetIndex::kNotFound) {
    return {f, CreationStatus::already_existed};
  }
  return {new_facet_slot(vertices, key, cls), CreationStatus::created_new};
}

// Precondition: no facet has these vertices (the callers have looked, in the index or among
// a cavity's facets; a second search here would cost what create_cell_slot_among saves).
std::uint32_t MeshDb::new_facet_slot(const std::uint32_t* vertices, const FacetIndex::Key& key, ModelIndex cls) {
  const std::uint32_t f = fslots_.allocate();
  if (f >= fcls_.size()) {
    fverts_.resize(f + 1);
    fcells_.resize(f + 1);
    fcls_.resize(f + 1);
  }
  fverts_[f] = {vertices[0], vertices[1], dim_ == 3 ? vertices[2] : kNone};
  fcells_[f] = {kNone, kNone};
  ++cell_less_facets_;
  fcls_[f] = cls;
  for (int i = 0; i < dim_; ++i) ++vfacet_uses_[vertices[i]];
  if (facet_index_current_) facet_index_.insert(key, f);
  return f;
}

std::vector<std::uint32_t> MeshDb::vertex_slots_of(std::span<const Handle> vertices, std::size_t expected,
                                                   const char* call) const {
  if (vertices.size() != expected) {
    throw DbError(ErrorCode::invalid_entity_count, call,
                  "expected " + std::to_string(expected) + " vertices, got " + std::to_string(vertices.size()));
  }
  std::vector<std::uint32_t> slots;
  for (Handle v : vertices) {
    check(v, call);
    if (v.kind() != EntityType::vertex) throw DbError(ErrorCode::invalid_entity_type, call, "not a vertex");
    slots.push_back(v.index());
  }
  for (std::size_t i = 0; i < slots.size(); ++i) {
    for (std::size_t j = i + 1; j < slots.size(); ++j) {
      if (slots[i] == slots[j]) throw DbError(ErrorCode::invalid_argument, call, "repeated vertex");
    }
  }
  return slots;
}

std::pair<Handle, CreationStatus> MeshDb::create_facet(std::span<const Handle> vertices, ModelIndex cls) {
  const auto slots = vertex_slots_of(vertices, static_cast<std::size_t>(dim_), "createEnt");
  check_classification(cls, "createEnt");
  auto [f, status] = create_facet_slot(slots.data(), cls);
  return {fslots_.handle(f), status};
}

void MeshDb::attach_cell_to_facet(std::uint32_t f, std::uint32_t c) {
  auto& side = fcells_[f];
  assert(side[1] == kNone && "a facet is on at most two cells");
  if (side[0] == kNone) {
    side[0] = c;
    --cell_less_facets_;
  } else {
    side[1] = c;
  }
}

std::uint32_t MeshDb::create_cell_slot(const std::uint32_t* vertices, ModelIndex cls, ModelIndex new_facet_cls) {
  return make_cell_slot(vertices, cls, [&](const std::array<std::uint32_t, 3>& fv) {
    return create_facet_slot(fv.data(), new_facet_cls).first;
  });
}

std::uint32_t MeshDb::create_cell_slot_among(const std::uint32_t* vertices, ModelIndex cls, ModelIndex new_facet_cls,
                                             NearbyFacets& nearby) {
  return make_cell_slot(vertices, cls, [&](const std::array<std::uint32_t, 3>& fv) {
    const FacetIndex::Key key = FacetIndex::key_of(fv.data(), dim_);
    for (const auto& [known, f] : nearby) {
      if (FacetIndex::same_key(known, key)) return f;
    }
    const std::uint32_t f = new_facet_slot(fv.data(), key, new_facet_cls);
    nearby.emplace_back(key, f);
    return f;
  });
}

std::uint32_t MeshDb::create_cell_slot_by_runs(const std::uint32_t* vertices, ModelIndex cls, ModelIndex new_facet_cls,
                                               const std::uint32_t* runs, std::span<std::uint32_t> run_facet) {
  assert(!facet_index_current_);
  int i = 0;  // make_cell_slot asks for the facets in local order
  return make_cell_slot(vertices, cls, [&](const std::array<std::uint32_t, 3>& fv) {
    std::uint32_t& f = run_facet[runs[i++]];
    if (f == kNone) f = new_facet_slot(fv.data(), FacetIndex::Key{}, new_facet_cls);  // the key: only for an index
    return f;
  });
}

template <typename FacetOf>
std::uint32_t MeshDb::make_cell_slot(const std::uint32_t* vertices, ModelIndex cls, FacetOf facet_of) {
  const std::uint32_t c = cslots_.allocate();
  if (c >= ccls_.size()) {
    cverts_.resize(c + 1);
    cfacets_.resize(c + 1);
    cvpos_.resize(c + 1);
    ccls_.resize(c + 1);
  }
  std::array<std::uint32_t, 4> verts{vertices[0], vertices[1], vertices[2], dim_ == 3 ? vertices[3] : kNone};
  cverts_[c] = verts;
  ccls_[c] = cls;
  cfacets_[c] = {kNone, kNone, kNone, kNone};
  for (int i = 0; i <= dim_; ++i) {
    const std::uint32_t f = facet_of(facet_of_cell(dim_, verts, i));
    attach_cell_to_facet(f, c);
    cfacets_[c][static_cast<std::size_t>(i)] = f;
    auto& around = vcells_[verts[static_cast<std::size_t>(i)]];
    cvpos_[c][static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(around.size());
    around.push_back(c);
  }
  return c;
}

std::pair<Handle, CreationStatus> MeshDb::create_cell(std::span<const Handle> vertices, ModelIndex cls) {
  const char* call = "createEnt";
  const auto slots = vertex_slots_of(vertices, static_cast<std::size_t>(dim_ + 1), call);
  check_classification(cls, call);
  // An existing cell on the same vertices is returned as it is (whatever its vertex order).
  for (std::uint32_t c : vcells_[slots[0]]) {
    auto& cv = cverts_[c];
    if (std::is_permutation(slots.begin(), slots.end(), cv.begin())) {
      return {cslots_.handle(c), CreationStatus::already_existed};
    }
  }
  const std::array<std::uint32_t, 4> verts{slots[0], slots[1], slots[2], dim_ == 3 ? slots[3] : kNone};
  std::array<std::uint32_t, 4> facets{kNone, kNone, kNone, kNone};  // the existing ones
  for (int i = 0; i <= dim_; ++i) {
    const auto fv = facet_of_cell(dim_, verts, i);
    const std::uint32_t f = facets[static_cast<std::size_t>(i)] = find_facet(fv.data());
    if (f != kNone && fcells_[f][1] != kNone) {
      throw DbError(ErrorCode::entity_creation_error, call, "a facet of the new cell already has two cells");
    }
  }
  if (orientation_of(slots.data()) <= 0) {
    throw DbError(ErrorCode::entity_creation_error, call, "the cell would be inverted or flat");
  }
  // A facet the new cell shares with a cell: the two must lie on opposite sides of it (what
  // problems() checks), else the new cell overlaps the other.
  for (int i = 0; i <= dim_; ++i) {
    const std::uint32_t f = facets[static_cast<std::size_t>(i)];
    if (f == kNone || fcells_[f][0] == kNone) continue;
    const std::uint32_t other = fcells_[f][0];
    std::uint32_t other_opposite = kNone;
    for (int k = 0; k <= dim_; ++k) {
      if (cfacets_[other][static_cast<std::size_t>(k)] == f) other_opposite = cverts_[other][static_cast<std::size_t>(k)];
    }
    const auto& sv = fverts_[f];
    auto side_of = [&](std::uint32_t opposite) {
      const std::uint32_t v[4] = {sv[0], sv[1], dim_ == 3 ? sv[2] : opposite, opposite};
      return orientation_of(v);
    };
    if (side_of(verts[static_cast<std::size_t>(i)]) * side_of(other_opposite) >= 0) {
      throw DbError(ErrorCode::entity_creation_error, call,
                    "the cell would overlap the cell already on its facet " + std::to_string(i) + " (same side)");
    }
  }
  return {cslots_.handle(create_cell_slot(slots.data(), cls, cls)), CreationStatus::created_new};
}

int MeshDb::orientation_of(const std::uint32_t* v) const {
  if (dim_ == 2) return geom::orient2d(vertex_xyz(v[0]), vertex_xyz(v[1]), vertex_xyz(v[2]));
  return geom::orient3d(vertex_xyz(v[0]), vertex_xyz(v[1]), vertex_xyz(v[2]), vertex_xyz(v[3]));
}

// ---- deletion ---------------------------------------------------------------------------------

void MeshDb::delete_cell_slot(std::uint32_t c) {
  for (int i = 0; i <= dim_; ++i) {
    auto& side = fcells_[cfacets_[c][static_cast<std::size_t>(i)]];
    if (side[0] == c) {
      side[0] = side[1];
    }
    side[1] = kNone;
    if (side[0] == kNone) ++cell_less_facets_;
    detach_cell_from_vertex(c, i);
  }
  tags_.forget(cslots_.handle(c));
  cslots_.release(c);
}

// O(1) whatever the vertex's degree: the last cell of the vertex's list takes c's place.
void MeshDb::detach_cell_from_vertex(std::uint32_t c, int corner) {
  const std::uint32_t v = cverts_[c][static_cast<std::size_t>(corner)];
  auto& around = vcells_[v];
  const std::uint32_t at = cvpos_[c][static_cast<std::size_t>(corner)];
  const std::uint32_t moved = around.back();
  around[at] = moved;
  around.pop_back();
  if (moved == c) return;
  for (std::size_t k = 0; k < 4; ++k) {
    if (cverts_[moved][k] == v) cvpos_[moved][k] = at;
  }
}

void MeshDb::delete_facet_slot(std::uint32_t f) {
  assert(fcells_[f][0] == kNone);
  --cell_less_facets_;
  if (facet_index_current_) facet_index_.erase(FacetIndex::key_of(fverts_[f].data(), dim_));
  for (int i = 0; i < dim_; ++i) --vfacet_uses_[fverts_[f][static_cast<std::size_t>(i)]];
  tags_.forget(fslots_.handle(f));
  fslots_.release(f);
}

void MeshDb::delete_entity(Handle h) {
  const char* call = "deleteEnt";
  check(h, call);
  const std::uint32_t i = h.index();
  if (h.kind() == cell_type()) {
    delete_cell_slot(i);
  } else if (h.kind() == facet_type()) {
    if (fcells_[i][0] != kNone) {
      throw DbError(ErrorCode::invalid_argument, call, "facet still bounds a cell: delete its cells first");
    }
    delete_facet_slot(i);
  } else {
    if (!vcells_[i].empty() || vfacet_uses_[i] != 0) {
      throw DbError(ErrorCode::invalid_argument, call, "vertex is still used: delete its cells and facets first");
    }
    tags_.forget(h);
    vslots_.release(i);
  }
}

void MeshDb::reserve_cells_at_vertices(std::span<const std::uint32_t> cells) {
  std::vector<std::uint32_t> count(vcells_.size(), 0);
  for (const std::uint32_t v : cells)
    if (v < count.size()) ++count[v];
  for (std::size_t v = 0; v < count.size(); ++v) vcells_[v].reserve(vcells_[v].size() + count[v]);
}

void MeshDb::reserve(std::size_t vertices, std::size_t facets, std::size_t cells) {
  xyz_.reserve(3 * vertices);
  vcls_.reserve(vertices);
  vcells_.reserve(vertices);
  vfacet_uses_.reserve(vertices);
  fverts_.reserve(facets);
  fcells_.reserve(facets);
  fcls_.reserve(facets);
  if (facet_index_current_) facet_index_.reserve(facets);
  cverts_.reserve(cells);
  cfacets_.reserve(cells);
  cvpos_.reserve(cells);
  ccls_.reserve(cells);
}

// ---- classification -----------------------------------------------------------------------------

ModelIndex MeshDb::classification(Handle h) const {
  check(h, "getEntClassification");
  const std::uint32_t i = h.index();
  if (h.kind() == EntityType::vertex) return vcls_[i];
  return h.kind() == cell_type() ? ccls_[i] : fcls_[i];
}

void MeshDb::set_classification(Handle h, ModelIndex cls) {
  check(h, "setEntClassification");
  check_classification(cls, "setEntClassification");
  const std::uint32_t i = h.index();
  if (h.kind() == EntityType::vertex) {
    vcls_[i] = cls;
  } else {
    (h.kind() == cell_type() ? ccls_[i] : fcls_[i]) = cls;
  }
}

}  // namespace meshswap::db
