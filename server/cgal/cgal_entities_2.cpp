#include "cgal_entities_2.hpp"

#include <algorithm>
#include <utility>

#include "db/error.hpp"

namespace meshswap::cgal {

using db::DbError;
using db::ErrorCode;

namespace {

using Tr2 = Triangulation2;
using Cell2 = CgalEntities2::Cell;
using Edge2 = CgalEntities2::Face;
using Vertex2 = CgalEntities2::Vertex;

/// The index in face f of the vertex not on edge e (f holds e).
int opposite(const Cell2& f, const Edge2& e) {
  int i = 0;
  while (f->vertex(i) == e.v[0] || f->vertex(i) == e.v[1]) ++i;
  return i;
}

Edge2 edge_key(const Vertex2& a, const Vertex2& b) { return &*a < &*b ? Edge2{{a, b}, Cell2()} : Edge2{{b, a}, Cell2()}; }

[[noreturn]] void no_adjacency_2d(Id entity, const char* call) {
  throw DbError(ErrorCode::not_supported, call, "this adjacency of entity " + std::to_string(entity));
}

}  // namespace

CgalEntities2::CgalEntities2(const io::MeshData& data)
    : CgalEntityTable(data), view_(mesh_->ct), region_handles_(handles_of(mesh_->regions)),
      edge_model_handles_(handles_of(mesh_->models)) {}

// ---- handles <-> CGAL -----------------------------------------------------------------------

Id CgalEntities2::cell_id(Cell c) {
  if (c->info().serial == 0) c->info().serial = give_serial(c);
  return tagged(Kind::cell, c->info().serial);
}

// ---- classification -----------------------------------------------------------------------

Id CgalEntities2::classification(Id h, const char* call) const {
  switch (kind_of(h)) {
    case Kind::vertex: return vertex_model(vertex(h, call)->info());
    case Kind::cell: return region_handles_[static_cast<std::size_t>(cell(h, call)->info().region - 1)];
    case Kind::facet: {
      const Face e = facet(h, call);
      const auto sides = view_.edge_cells(e);
      const Cell f = view_.is_cell(sides[0]) ? sides[0] : sides[1];
      const int model = f->info().edge_model[static_cast<std::size_t>(opposite(f, e))];
      return model != 0 ? edge_model_handles_[static_cast<std::size_t>(model - 1)]
                        : region_handles_[static_cast<std::size_t>(f->info().region - 1)];
    }
    default: no_such("entity", h, call);
  }
}

CgalEntities2::Model CgalEntities2::model_face(Id handle, const char* call) const {
  if (handle != 0)
    throw DbError(ErrorCode::not_supported, call, "a 2D cavity on CGAL is an edge flip: it makes no new boundary");
  return 0;
}

// ---- listing and adjacency --------------------------------------------------------------------

std::vector<Id> CgalEntities2::facets() {
  std::vector<Id> out;
  for (const Face& e : view_.edges_in_scope()) out.push_back(facet_id(e));
  return out;
}

std::vector<Id> CgalEntities2::cells() {
  std::vector<Id> out;
  for (auto f = mesh_->ct.finite_faces_begin(); f != mesh_->ct.finite_faces_end(); ++f)
    if (f->info().region != 0) out.push_back(cell_id(f));
  return out;
}

void CgalEntities2::adjacent(Id entity, idl::EntityType type, std::vector<Id>& out, const char* call) {
  using idl::EntityType;
  switch (kind_of(entity)) {
    case Kind::cell: {
      const Cell c = cell(entity, call);
      if (type == EntityType::VERTEX) {
        for (const Vertex& v : view_.cell_vertices(c)) out.push_back(vertex_id(v));
      } else if (type == EntityType::EDGE) {
        for (const Face& e : view_.cell_edges(c)) out.push_back(facet_id(e));
      } else {
        no_adjacency_2d(entity, call);
      }
      return;
    }
    case Kind::facet: {
      const Face e = facet(entity, call);
      std::array<Cell, 2> sides = view_.edge_cells(e);
      if (!view_.is_cell(sides[0])) std::swap(sides[0], sides[1]);
      std::array<Vertex, 2> v = e.v;
      if (v[1]->info() < v[0]->info()) std::swap(v[0], v[1]);
      // A face has the directed edge v0 -> v1 on its left when it runs counter-clockwise in it.
      const auto on_left = [&](const Cell& f) { return f->vertex(Tr2::ccw(opposite(f, e))) == v[0]; };
      if (view_.is_cell(sides[1]) && !on_left(sides[0])) std::swap(sides[0], sides[1]);
      if (!view_.is_cell(sides[1]) && !on_left(sides[0])) std::swap(v[0], v[1]);
      if (type == EntityType::VERTEX) {
        for (const Vertex& x : v) out.push_back(vertex_id(x));
      } else if (type == EntityType::FACE) {
        for (const Cell& c : sides)
          if (view_.is_cell(c)) out.push_back(cell_id(c));
      } else {
        no_adjacency_2d(entity, call);
      }
      return;
    }
    case Kind::vertex: {
      const Vertex v = vertex(entity, call);
      if (type != EntityType::FACE) no_adjacency_2d(entity, call);
      auto f = mesh_->ct.incident_faces(v), done = f;
      do {
        if (!mesh_->ct.is_infinite(f) && f->info().region != 0) out.push_back(cell_id(f));
      } while (++f != done);
      return;
    }
    default: no_such("entity", entity, call);
  }
}

// ---- the flip ---------------------------------------------------------------------------------

// An edge flip, as CgalView2D::replace_cells takes it:
//
//        q                 q
//      / | \             /   \      old: two faces of one region on the free edge p-q
//     r  |  s    ->     r --- s     new: two counter-clockwise faces on r-s, which is no
//      \ | /             \   /           edge yet, with the old faces' outer edges each
//        p                 p             running the same way
void CgalEntities2::check_flip(std::span<const Cell> old_cells, std::span<const NewCell> new_cells,
                               const std::string& where) {
  const auto fail = [&](const std::string& why) { throw DbError(ErrorCode::entity_creation_error, where, why); };
  if (old_cells.size() != 2 || new_cells.size() != 2)
    fail("a 2D cavity on CGAL is an edge flip: two faces for two");
  const Cell a = old_cells[0], b = old_cells[1];
  if (a == b) fail("an old face named twice");
  if (a->info().region != b->info().region) fail("the old faces are of different regions");
  if (!a->has_neighbor(b)) fail("the old faces share no edge");
  if (a->is_constrained(a->index(b))) fail("the old faces share a model edge (constrained: never flipped)");
  // Directed edges: the old faces' outer ones must be the new faces' outer ones.
  std::vector<std::pair<Vertex, Vertex>> outer_old, outer_new;
  const auto outer_of = [](const std::array<Vertex, 3> (&faces)[2], std::vector<std::pair<Vertex, Vertex>>& out) {
    for (const auto& f : faces)
      for (int i = 0; i < 3; ++i) {
        const std::pair<Vertex, Vertex> d{f[static_cast<std::size_t>(i)], f[static_cast<std::size_t>((i + 1) % 3)]};
        const bool inner = std::any_of(std::begin(faces), std::end(faces), [&](const auto& g) {
          for (int j = 0; j < 3; ++j)
            if (g[static_cast<std::size_t>(j)] == d.second && g[static_cast<std::size_t>((j + 1) % 3)] == d.first)
              return true;
          return false;
        });
        if (!inner) out.push_back(d);
      }
  };
  const std::array<Vertex, 3> olds[2] = {view_.cell_vertices(a), view_.cell_vertices(b)};
  const std::array<Vertex, 3> news[2] = {new_cells[0], new_cells[1]};
  for (const auto& f : news) {
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) fail("a new face names one vertex twice");
    if (CGAL::orientation(f[0]->point(), f[1]->point(), f[2]->point()) != CGAL::LEFT_TURN)
      fail("a new face is not counter-clockwise (CGAL's exact orientation)");
  }
  outer_of(olds, outer_old);
  outer_of(news, outer_new);
  std::sort(outer_old.begin(), outer_old.end());
  std::sort(outer_new.begin(), outer_new.end());
  if (outer_new.size() != 4 || outer_old != outer_new)
    fail("the new faces do not cover the old faces' quadrilateral (their outer edges differ)");
  for (const auto& f : news)
    for (int i = 0; i < 3; ++i) {
      const Vertex x = f[static_cast<std::size_t>(i)], y = f[static_cast<std::size_t>((i + 1) % 3)];
      const bool outer = std::binary_search(outer_new.begin(), outer_new.end(), std::pair{x, y});
      if (!outer && view_.is_live(edge_key(x, y))) fail("the new diagonal is already an edge of the mesh");
    }
}

void CgalEntities2::apply_cavity(std::span<const Cell> old_cells, std::span<const NewCell> new_cells, const Model&,
                                 const std::string& where, std::vector<Id>& cells, std::vector<Id>& facets) {
  check_flip(old_cells, new_cells, where);
  const Face diagonal = view_.cell_edges(old_cells[0])[static_cast<std::size_t>(old_cells[0]->index(old_cells[1]))];
  for (const Cell c : old_cells)
    if (c->info().serial != 0) forget_serial(c->info().serial);
  for (const Cell c : view_.replace_cells(old_cells, new_cells)) {
    cells.push_back(cell_id(c));
    for (const Face& e : view_.cell_edges(c)) facets.push_back(facet_id(e));
  }
  facets_.retire(diagonal);
}

}  // namespace meshswap::cgal
