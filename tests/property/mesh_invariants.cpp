#include "mesh_invariants.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "geometry/predicates.hpp"

namespace meshswap::testing {
namespace {

constexpr std::uint32_t kUnused = ~0u;
constexpr double kRelative = 1e-12;

std::string name(io::ModelRef r) { return "(" + std::to_string(r.dim) + ", " + std::to_string(r.tag) + ")"; }

std::string name(const FacetKey& k) {
  std::string s = "facet {" + std::to_string(k[0]) + " " + std::to_string(k[1]);
  if (k[2] != kUnused) s += " " + std::to_string(k[2]);
  return s + "}";
}

const double* at(const io::MeshData& m, std::uint32_t v) { return &m.xyz[3 * std::size_t{v}]; }

double signed_volume(const io::MeshData& m, const std::uint32_t* v) {
  const double *a = at(m, v[0]), *b = at(m, v[1]), *c = at(m, v[2]);
  if (m.dim == 2) return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  const double* d = at(m, v[3]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
               x[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (w[1] * x[2] - w[2] * x[1]) - u[1] * (w[0] * x[2] - w[2] * x[0]) +
          u[2] * (w[0] * x[1] - w[1] * x[0])) /
         6;
}

int orientation(const io::MeshData& m, const std::uint32_t* v) {
  if (m.dim == 2) return geom::orient2d(at(m, v[0]), at(m, v[1]), at(m, v[2]));
  return geom::orient3d(at(m, v[0]), at(m, v[1]), at(m, v[2]), at(m, v[3]));
}

/// The area vector of a cell's facet (its vertices f, the cell's other vertex `apex`),
/// pointing away from the cell; its length is the facet's area (2D: the edge's length).
std::array<double, 3> outward_area(const io::MeshData& m, const FacetKey& f, std::uint32_t apex) {
  const double *a = at(m, f[0]), *b = at(m, f[1]), *p = at(m, apex);
  std::array<double, 3> n;
  if (m.dim == 2) {
    n = {b[1] - a[1], a[0] - b[0], 0.0};
  } else {
    const double* c = at(m, f[2]);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    n = {0.5 * (u[1] * w[2] - u[2] * w[1]), 0.5 * (u[2] * w[0] - u[0] * w[2]), 0.5 * (u[0] * w[1] - u[1] * w[0])};
  }
  const double towards_apex = n[0] * (p[0] - a[0]) + n[1] * (p[1] - a[1]) + n[2] * (p[2] - a[2]);
  if (towards_apex > 0) n = {-n[0], -n[1], -n[2]};
  return n;
}

double norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

bool near(double a, double b, double scale) { return std::abs(a - b) <= kRelative * scale; }

struct Side {
  std::size_t cell;
  std::uint32_t apex;
};

}  // namespace

MeshInvariants invariants_of(const io::MeshData& mesh) {
  MeshInvariants out;
  out.dim = mesh.dim;
  out.xyz.assign(mesh.xyz.begin(), mesh.xyz.end());
  out.vertex_class = mesh.vertex_class;
  const auto n = static_cast<std::size_t>(mesh.dim + 1);
  auto problem = [&](std::string s) {
    if (out.problems.size() < 20) out.problems.push_back(std::move(s));
  };

  std::set<io::ModelRef> model;
  for (const auto& e : mesh.model) model.insert(e.ref);
  std::map<FacetKey, io::ModelRef> listed;
  const auto fsize = static_cast<std::size_t>(mesh.dim);
  for (std::size_t f = 0; f < mesh.facet_count(); ++f) {
    FacetKey k{kUnused, kUnused, kUnused};
    std::copy_n(&mesh.facets[fsize * f], fsize, k.begin());
    std::sort(k.begin(), k.end());
    if (!listed.emplace(k, mesh.facet_class[f]).second) problem(name(k) + " is listed twice");
  }

  std::map<FacetKey, std::vector<Side>> sides;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const std::uint32_t* v = &mesh.cells[n * c];
    const io::ModelRef region = mesh.cell_class[c];
    if (region.dim != mesh.dim || !model.count(region)) problem("cell " + std::to_string(c) + " is on " + name(region));
    if (orientation(mesh, v) <= 0) problem("cell " + std::to_string(c) + " is inverted or flat");
    const double vol = signed_volume(mesh, v);
    out.total_volume += vol;
    out.region_volume[region] += vol;
    ++out.region_cells[region];
    for (std::size_t skip = 0; skip < n; ++skip) {
      FacetKey k{kUnused, kUnused, kUnused};
      std::size_t j = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (i != skip) k[j++] = v[i];
      std::sort(k.begin(), k.end());
      sides[k].push_back({c, v[skip]});
    }
  }

  for (const auto& [k, on] : sides) {
    if (on.size() > 2) {
      problem(name(k) + " is on " + std::to_string(on.size()) + " cells");
      continue;
    }
    const bool boundary = on.size() == 1;
    const io::ModelRef r0 = mesh.cell_class[on[0].cell];
    const io::ModelRef r1 = boundary ? r0 : mesh.cell_class[on[1].cell];
    if (!boundary && r0 == r1) continue;  // interior
    const auto it = listed.find(k);
    if (it == listed.end()) {
      problem(std::string(boundary ? "boundary " : "interface ") + name(k) + " is not listed");
      continue;
    }
    const io::ModelRef face = it->second;
    if (face.dim != mesh.dim - 1 || !model.count(face)) problem(name(k) + " is classified on " + name(face));
    if (!boundary) {
      out.interfaces.insert({k, face, std::min(r0, r1), std::max(r0, r1)});
      continue;
    }
    out.boundary.insert({k, face});
    const std::array<double, 3> a = outward_area(mesh, k, on[0].apex);
    out.face_area[face] += norm(a);
    auto& sum = out.face_vector_area[face];
    for (int i = 0; i < 3; ++i) sum[static_cast<std::size_t>(i)] += a[static_cast<std::size_t>(i)];
    for (std::size_t i = 0; i < fsize; ++i) out.face_vertices[face].insert(k[i]);
  }
  return out;
}

std::vector<std::string> swap_broke(const MeshInvariants& before, const MeshInvariants& after, bool fixed_boundary) {
  std::vector<std::string> out;
  auto broke = [&](const std::string& what) { out.push_back(what); };
  for (const std::string& p : after.problems) broke("after: " + p);
  if (after.xyz.size() != before.xyz.size()) broke("the number of vertices changed");
  else if (!std::equal(after.xyz.begin(), after.xyz.end(), before.xyz.begin()))
    broke("a vertex moved (coordinates differ)");
  if (after.vertex_class != before.vertex_class) broke("a vertex changed classification");

  const double scale = std::abs(before.total_volume);
  if (!near(after.total_volume, before.total_volume, scale)) {
    std::ostringstream s;
    s.precision(17);
    s << "total volume " << before.total_volume << " became " << after.total_volume;
    broke(s.str());
  }
  if (after.region_volume.size() != before.region_volume.size()) broke("the set of regions changed");
  for (const auto& [r, v] : before.region_volume) {
    const auto it = after.region_volume.find(r);
    if (it == after.region_volume.end()) broke("region " + name(r) + " lost all its cells");
    else if (!near(it->second, v, scale)) broke("the volume of region " + name(r) + " changed");
  }
  if (before.dim == 2 && after.region_cells != before.region_cells)
    broke("the number of triangles of a region changed (2D swaps keep it)");

  if (after.interfaces != before.interfaces) broke("the interface facets between regions changed");

  if (fixed_boundary) {
    if (after.boundary != before.boundary) broke("the boundary facets changed (the boundary is fixed)");
  } else {
    double total = 0;
    for (const auto& [f, a] : before.face_area) total += a;
    if (after.face_area.size() != before.face_area.size()) broke("the set of model faces on the boundary changed");
    for (const auto& [f, a] : before.face_area) {
      const auto it = after.face_area.find(f);
      if (it == after.face_area.end()) {
        broke("model face " + name(f) + " has no boundary facet left");
        continue;
      }
      if (!near(it->second, a, total)) broke("the area of model face " + name(f) + " changed");
      const auto& va = before.face_vector_area.at(f);
      const auto& vb = after.face_vector_area.at(f);
      for (std::size_t i = 0; i < 3; ++i) {
        if (!near(va[i], vb[i], total)) {
          broke("the area vector of model face " + name(f) + " changed (a facet left its plane)");
          break;
        }
      }
      if (after.face_vertices.at(f) != before.face_vertices.at(f)) broke("the vertices of model face " + name(f) + " changed");
    }
  }
  return out;
}

}  // namespace meshswap::testing
