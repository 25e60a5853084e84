#include "cgal_entities_3.hpp"

#include <algorithm>
#include <iterator>
#include <string>
#include <utility>

#include "cgal_cavity_check_3.hpp"
#include "db/error.hpp"

namespace meshswap::cgal {

using db::DbError;
using db::ErrorCode;

CgalEntities3::CgalEntities3(const io::MeshData& data)
    : CgalEntityTable(data), view_(mesh_->c3t3), region_handles_(handles_of(mesh_->regions)),
      patch_handles_(handles_of(mesh_->patches)) {}

// ---- handles <-> CGAL -----------------------------------------------------------------------

Id CgalEntities3::cell_id(Cell c) {
  const std::size_t stamp = c->time_stamp();
  if (stamp >= serial_of_stamp_.size()) serial_of_stamp_.resize(std::max(stamp + 1, 2 * serial_of_stamp_.size()));
  if (serial_of_stamp_[stamp] == 0) serial_of_stamp_[stamp] = give_serial(c);
  return tagged(Kind::cell, serial_of_stamp_[stamp]);
}

// ---- classification -----------------------------------------------------------------------

Id CgalEntities3::model_handle(const Model& m) const {
  const auto& by_index = m.dim == 3 ? region_handles_ : patch_handles_;
  const int index = m.dim == 3 ? m.region : m.patch;
  return index >= 1 && static_cast<std::size_t>(index) <= by_index.size() ? by_index[index - 1] : 0;
}

CgalEntities3::Model CgalEntities3::model_face(Id handle, const char* call) const {
  if (handle == 0) return Model{2, {}, {}};
  const auto at = std::find(patch_handles_.begin(), patch_handles_.end(), handle);
  if (at == patch_handles_.end())
    throw DbError(ErrorCode::invalid_entity_handle, call,
                  "model entity " + std::to_string(handle) + " is not a model face of the CGAL mesh's boundary");
  return Model{2, {}, static_cast<int>(at - patch_handles_.begin()) + 1};
}

Id CgalEntities3::classification(Id h, const char* call) const {
  switch (kind_of(h)) {
    case Kind::vertex: return vertex_model(vertex(h, call)->time_stamp() - 1);
    case Kind::cell: return model_handle(view_.cell_region(cell(h, call)));
    case Kind::facet: return model_handle(view_.face_model(facet(h, call)));
    default: no_such("entity", h, call);
  }
}

// ---- listing ----------------------------------------------------------------------------------

std::vector<Id> CgalEntities3::facets() {
  std::vector<Id> out;
  for (const Face& f : view_.faces_in_scope()) out.push_back(facet_id(f));
  return out;
}

std::vector<Id> CgalEntities3::cells() {
  std::vector<Id> out;
  out.reserve(mesh_->c3t3.number_of_cells_in_complex());
  for (auto c = mesh_->c3t3.cells_in_complex_begin(); c != mesh_->c3t3.cells_in_complex_end(); ++c) out.push_back(cell_id(c));
  return out;
}

// ---- adjacency --------------------------------------------------------------------------------

namespace {

using Cell3 = CgalEntities3::Cell;
using Face3 = CgalEntities3::Face;
using Vertex3 = CgalEntities3::Vertex;

std::uint32_t place(const Vertex3& v) { return static_cast<std::uint32_t>(v->time_stamp() - 1); }

/// Whether the facet's vertices in rising input place face out of cell c (positive, CGAL's:
/// the facet opposite vertex i, its other vertices in rising local order, faces out of c
/// when i is even), so that a facet's two cells see it from opposite sides.
bool faces_out_of(const Cell3& c, const Face3& f) {
  int i = 0;
  while (c->vertex(i) == f.v[0] || c->vertex(i) == f.v[1] || c->vertex(i) == f.v[2]) ++i;
  std::array<std::uint32_t, 3> local{};
  for (int j = 0, n = 0; j < 4; ++j)
    if (j != i) local[static_cast<std::size_t>(n++)] = place(c->vertex(j));
  const int inversions = (local[0] > local[1]) + (local[0] > local[2]) + (local[1] > local[2]);
  return (i % 2 == 0) != (inversions % 2 == 1);
}

[[noreturn]] void no_adjacency(Id entity, const char* call) {
  throw DbError(ErrorCode::not_supported, call, "this adjacency of entity " + std::to_string(entity));
}

}  // namespace

void CgalEntities3::adjacent(Id entity, idl::EntityType type, std::vector<Id>& out, const char* call) {
  using idl::EntityType;
  switch (kind_of(entity)) {
    case Kind::cell: {
      const Cell c = cell(entity, call);
      if (type == EntityType::VERTEX) {
        for (const Vertex& v : view_.cell_vertices(c)) out.push_back(vertex_id(v));
      } else if (type == EntityType::FACE) {
        for (const Face& f : view_.cell_faces(c)) out.push_back(facet_id(f));
      } else {
        no_adjacency(entity, call);
      }
      return;
    }
    case Kind::facet: {
      const Face f = facet(entity, call);
      std::array<Cell, 2> sides = view_.face_cells(f);
      if (!view_.is_cell(sides[0])) std::swap(sides[0], sides[1]);
      const bool one_cell = !view_.is_cell(sides[1]);
      if (!one_cell && !faces_out_of(sides[0], f)) std::swap(sides[0], sides[1]);
      if (type == EntityType::VERTEX) {
        std::array<Vertex, 3> v = f.v;
        std::sort(v.begin(), v.end(), [](const Vertex& a, const Vertex& b) { return place(a) < place(b); });
        if (one_cell && !faces_out_of(sides[0], f)) std::swap(v[1], v[2]);
        for (const Vertex& x : v) out.push_back(vertex_id(x));
      } else if (type == EntityType::REGION) {
        for (const Cell& c : sides)
          if (view_.is_cell(c)) out.push_back(cell_id(c));
      } else {
        no_adjacency(entity, call);
      }
      return;
    }
    case Kind::vertex: {
      const Vertex v = vertex(entity, call);
      if (type != EntityType::REGION) no_adjacency(entity, call);
      std::vector<Cell> around;
      mesh_->c3t3.triangulation().incident_cells(v, std::back_inserter(around));
      for (const Cell& c : around)
        if (mesh_->c3t3.is_in_complex(c)) out.push_back(cell_id(c));
      return;
    }
    default: no_such("entity", entity, call);
  }
}

// ---- replacement ------------------------------------------------------------------------------

void CgalEntities3::apply_cavity(std::span<const Cell> old_cells, std::span<const NewCell> new_cells,
                                 const Model& new_boundary, const std::string& where, std::vector<Id>& cells,
                                 std::vector<Id>& facets) {
  check_cgal_cavity(*this, old_cells, new_cells, new_boundary, where);
  std::vector<Face> old_faces;
  for (const Cell c : old_cells) {
    for (const Face& f : view_.cell_faces(c)) old_faces.push_back(f);
    if (c->time_stamp() < serial_of_stamp_.size()) {
      forget_serial(serial_of_stamp_[c->time_stamp()]);
      serial_of_stamp_[c->time_stamp()] = 0;
    }
  }
  const std::vector<Cell> made = view_.replace_cells(old_cells, new_cells, new_boundary);
  std::vector<Face> new_faces;
  for (const Cell c : made) {
    cells.push_back(cell_id(c));
    for (const Face& f : view_.cell_faces(c)) {
      new_faces.push_back(f);
      facets.push_back(facet_id(f));
    }
  }
  for (const Face& f : old_faces)
    if (std::find(new_faces.begin(), new_faces.end(), f) == new_faces.end()) facets_.retire(f);
}

}  // namespace meshswap::cgal
