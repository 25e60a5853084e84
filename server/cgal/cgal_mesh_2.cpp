#include "cgal_mesh_2.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "load_support.hpp"

namespace meshswap::cgal {
namespace {

// (Names of their own in the library: its sources may compile as one unit.)
using Tr2 = Triangulation2;
using Vertex2 = Tr2::Vertex_handle;
using Face2 = Tr2::Face_handle;

std::pair<std::uint32_t, std::uint32_t> rising_pair(std::uint32_t a, std::uint32_t b) { return {std::min(a, b), std::max(a, b)}; }

/// The face of the triangle (a, b, c), or none.
Face2 face_of(const Tr2& ct, Vertex2 a, Vertex2 b, Vertex2 c) {
  Face2 f;
  return ct.is_face(a, b, c, f) ? f : Face2();
}

}  // namespace

void load(CgalMesh2& mesh, const io::MeshData& data) {
  if (data.dim != 2) throw std::invalid_argument("not a 2D mesh (dimension " + std::to_string(data.dim) + ")");
  Tr2& ct = mesh.ct;
  Vertex2 hint;
  for (std::size_t v = 0; v < data.vertex_count(); ++v) {
    hint = ct.insert(Kernel2::Point_2(data.xyz[3 * v], data.xyz[3 * v + 1]), hint == Vertex2() ? Face2() : hint->face());
    if (ct.number_of_vertices() != v + 1) throw std::invalid_argument("vertex " + std::to_string(v) + " lies on another");
    hint->info() = static_cast<std::uint32_t>(v);
    mesh.vertices.push_back(hint);
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> model_of_edge;
  ModelNumbers region_index(mesh.regions), model_index(mesh.models);
  for (std::size_t e = 0; e < data.facet_count(); ++e)
    model_of_edge[rising_pair(data.facets[2 * e], data.facets[2 * e + 1])] = model_index.number_of(data.facet_class[e]);
  for (std::size_t c = 0; c < data.cell_count(); ++c)
    for (std::size_t k = 0; k < 3; ++k)
      ct.insert_constraint(mesh.vertices[data.cells[3 * c + k]], mesh.vertices[data.cells[3 * c + (k + 1) % 3]]);
  if (ct.number_of_vertices() != data.vertex_count()) throw std::invalid_argument("the triangles' edges cross");
  for (std::size_t c = 0; c < data.cell_count(); ++c) {
    const std::uint32_t* t = &data.cells[3 * c];
    const Face2 f = face_of(ct, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    if (f == Face2())
      throw std::invalid_argument("triangle " + std::to_string(c) + " is not a face of CGAL's constrained triangulation");
    f->info().region = region_index.number_of(data.cell_class[c]);
  }
  for (auto e = ct.all_edges_begin(); e != ct.all_edges_end(); ++e) {
    const auto [f, i] = *e;
    const Face2 n = f->neighbor(i);
    const int j = n->index(f);
    const Vertex2 a = f->vertex(Tr2::ccw(i)), b = f->vertex(Tr2::cw(i));
    int model = 0;
    if (!ct.is_infinite(a) && !ct.is_infinite(b)) {
      const auto found = model_of_edge.find(rising_pair(a->info(), b->info()));
      if (found != model_of_edge.end()) model = found->second;
    }
    f->info().edge_model[static_cast<std::size_t>(i)] = n->info().edge_model[static_cast<std::size_t>(j)] = model;
    f->set_constraint(i, model != 0);
    n->set_constraint(j, model != 0);
  }
  mesh.rest = what_cgal_does_not_hold(data);
  if (const std::string fault = validity_fault(mesh); !fault.empty())
    throw std::invalid_argument("not a valid CGAL triangulation after loading: " + fault);
}

io::MeshData to_mesh_data(const CgalMesh2& mesh) {
  io::MeshData out = mesh.rest;
  for (const Vertex2& v : mesh.vertices) out.xyz.insert(out.xyz.end(), {v->point().x(), v->point().y(), 0.0});
  for (auto f = mesh.ct.finite_faces_begin(); f != mesh.ct.finite_faces_end(); ++f) {
    if (f->info().region == 0) continue;
    for (int k = 0; k < 3; ++k) out.cells.push_back(f->vertex(k)->info());
    out.cell_class.push_back(mesh.regions.at(static_cast<std::size_t>(f->info().region - 1)));
  }
  for (auto e = mesh.ct.finite_edges_begin(); e != mesh.ct.finite_edges_end(); ++e) {
    const auto [f, i] = *e;
    const int model = f->info().edge_model[static_cast<std::size_t>(i)];
    if (model == 0) continue;
    out.facets.insert(out.facets.end(), {f->vertex(Tr2::ccw(i))->info(), f->vertex(Tr2::cw(i))->info()});
    out.facet_class.push_back(mesh.models.at(static_cast<std::size_t>(model - 1)));
  }
  return out;
}

std::string validity_fault(const CgalMesh2& mesh) {
  try {
    if (!mesh.ct.is_valid()) return "CGAL's Constrained_triangulation_2::is_valid() fails";
  } catch (const CGAL::Failure_exception& e) {  // is_valid asserts, where CGAL's assertions are on
    return "CGAL's Constrained_triangulation_2::is_valid() fails: " + one_line(e.what());
  }
  for (auto f = mesh.ct.all_faces_begin(); f != mesh.ct.all_faces_end(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const Face2 n = f->neighbor(i);
      const int j = n->index(f);
      if (f->info().edge_model[static_cast<std::size_t>(i)] != n->info().edge_model[static_cast<std::size_t>(j)])
        return "an edge's two sides name different model edges";
      if (f->info().region != n->info().region && f->info().edge_model[static_cast<std::size_t>(i)] == 0)
        return "an edge between two regions is on no model edge";
    }
  }
  return {};
}

}  // namespace meshswap::cgal
