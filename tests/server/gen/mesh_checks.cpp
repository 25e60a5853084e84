#include "mesh_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "geometry/predicates.hpp"

namespace meshswap::gen::test {
namespace {

using Entities = std::set<io::ModelRef>;

void expect_known(const Entities& known, const io::ModelRef& ref, const char* what) {
  EXPECT_TRUE(known.count(ref)) << what << " names unknown model entity (" << ref.dim << ", "
                                << ref.tag << ")";
}

void expect_refs(const Entities& known, const std::vector<io::ModelRef>& refs, int dim,
                 const char* what) {
  for (const auto& ref : refs) {
    expect_known(known, ref, what);
    if (dim >= 0) {
      EXPECT_EQ(ref.dim, dim) << what;
    }
  }
}

}  // namespace

void expect_consistent(const io::MeshData& mesh) {
  ASSERT_TRUE(mesh.dim == 2 || mesh.dim == 3);
  const auto corners = static_cast<std::size_t>(mesh.dim + 1);
  ASSERT_EQ(mesh.xyz.size() % 3, 0u);
  ASSERT_EQ(mesh.vertex_class.size(), mesh.vertex_count());
  ASSERT_EQ(mesh.cells.size(), corners * mesh.cell_class.size());
  ASSERT_EQ(mesh.facets.size(), static_cast<std::size_t>(mesh.dim) * mesh.facet_class.size());
  for (const auto v : mesh.cells) ASSERT_LT(v, mesh.vertex_count());
  for (const auto v : mesh.facets) ASSERT_LT(v, mesh.vertex_count());
  Entities known;
  for (const auto& e : mesh.model) EXPECT_TRUE(known.insert(e.ref).second) << "duplicate entity";
  for (const auto& e : mesh.model) {
    for (const int tag : e.boundary_tags) expect_known(known, {e.ref.dim - 1, tag}, "boundary");
  }
  expect_refs(known, mesh.vertex_class, -1, "vertex");
  expect_refs(known, mesh.cell_class, mesh.dim, "cell");
  expect_refs(known, mesh.facet_class, mesh.dim - 1, "facet");
  for (const auto& lower : mesh.lower) {
    ASSERT_EQ(lower.vertices.size(), static_cast<std::size_t>(lower.dim + 1) * lower.classes.size());
    expect_refs(known, lower.classes, lower.dim, "lower element");
  }
  for (const auto& group : mesh.physicals) {
    for (const int tag : group.entity_tags) expect_known(known, {group.dim, tag}, "physical");
  }
}

std::vector<std::vector<std::uint32_t>> facets_on_one_cell(const io::MeshData& mesh) {
  const auto corners = static_cast<std::size_t>(mesh.dim + 1);
  std::vector<std::vector<std::uint32_t>> all;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    for (std::size_t skip = 0; skip < corners; ++skip) {
      std::vector<std::uint32_t> f;
      for (std::size_t j = 0; j < corners; ++j) {
        if (j != skip) f.push_back(mesh.cells[corners * c + j]);
      }
      std::sort(f.begin(), f.end());
      all.push_back(std::move(f));
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<std::vector<std::uint32_t>> once;
  for (std::size_t k = 0; k < all.size();) {
    std::size_t run = 1;
    while (k + run < all.size() && all[k + run] == all[k]) ++run;
    EXPECT_LE(run, 2u) << "a facet on " << run << " cells";
    if (run == 1) once.push_back(all[k]);
    k += run;
  }
  return once;
}

std::vector<std::vector<std::uint32_t>> listed_facets(const io::MeshData& mesh) {
  const auto n = static_cast<std::size_t>(mesh.dim);
  std::vector<std::vector<std::uint32_t>> out;
  for (std::size_t f = 0; f < mesh.facet_count(); ++f) {
    std::vector<std::uint32_t> facet(mesh.facets.begin() + static_cast<std::ptrdiff_t>(n * f),
                                     mesh.facets.begin() + static_cast<std::ptrdiff_t>(n * (f + 1)));
    std::sort(facet.begin(), facet.end());
    out.push_back(std::move(facet));
  }
  std::sort(out.begin(), out.end());
  return out;
}

const double* point(const io::MeshData& mesh, std::uint32_t v) { return &mesh.xyz[3 * v]; }

long double cell_measure(const io::MeshData& mesh, std::size_t c) {
  const auto corners = static_cast<std::size_t>(mesh.dim + 1);
  const std::uint32_t* v = &mesh.cells[corners * c];
  long double e[3][3];
  for (std::size_t k = 1; k < corners; ++k) {
    for (int i = 0; i < 3; ++i) {
      e[k - 1][i] = static_cast<long double>(point(mesh, v[k])[i]) - point(mesh, v[0])[i];
    }
  }
  if (mesh.dim == 2) return (e[0][0] * e[1][1] - e[0][1] * e[1][0]) / 2;
  return (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
          e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
          e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) / 6;
}

int cell_orientation(const io::MeshData& mesh, std::size_t c) {
  const auto corners = static_cast<std::size_t>(mesh.dim + 1);
  const std::uint32_t* v = &mesh.cells[corners * c];
  if (mesh.dim == 2) return geom::orient2d(point(mesh, v[0]), point(mesh, v[1]), point(mesh, v[2]));
  return geom::orient3d(point(mesh, v[0]), point(mesh, v[1]), point(mesh, v[2]), point(mesh, v[3]));
}

void expect_positive_cells_filling(const io::MeshData& mesh, double total) {
  long double sum = 0;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    ASSERT_EQ(cell_orientation(mesh, c), 1) << "cell " << c;
    sum += cell_measure(mesh, c);
  }
  EXPECT_NEAR(static_cast<double>(sum), total, total * 1e-12);
}

int cube_face_plane(const io::MeshData& mesh, const std::uint32_t* tri) {
  for (int a = 0; a < 3; ++a) {
    for (const double s : {-1.0, 1.0}) {
      if (point(mesh, tri[0])[a] == s && point(mesh, tri[1])[a] == s && point(mesh, tri[2])[a] == s) {
        return 2 * a + static_cast<int>(s + 1) / 2;
      }
    }
  }
  return -1;
}

namespace {
double triangle_area(const double* a, const double* b, const double* c) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  return std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) / 2;
}
}  // namespace

void expect_facets_tile_cube_faces(const io::MeshData& mesh, double area_tolerance) {
  const double centre[3] = {0, 0, 0};
  std::map<int, std::set<io::ModelRef>> classes_on_plane;
  long double area[6] = {};
  for (std::size_t f = 0; f < mesh.facet_count(); ++f) {
    const std::uint32_t* tri = &mesh.facets[3 * f];
    const int plane = cube_face_plane(mesh, tri);
    ASSERT_GE(plane, 0) << "facet " << f << " is not on a cube face";
    EXPECT_EQ(geom::orient3d(point(mesh, tri[0]), point(mesh, tri[1]), point(mesh, tri[2]), centre), -1)
        << "facet " << f << " does not face outwards";
    classes_on_plane[plane].insert(mesh.facet_class[f]);
    area[plane] += triangle_area(point(mesh, tri[0]), point(mesh, tri[1]), point(mesh, tri[2]));
  }
  ASSERT_EQ(classes_on_plane.size(), 6u);
  std::set<io::ModelRef> all;
  for (const auto& [plane, classes] : classes_on_plane) {
    EXPECT_EQ(classes.size(), 1u) << "plane " << plane;
    EXPECT_NEAR(static_cast<double>(area[plane]), 4.0, area_tolerance) << "plane " << plane;
    all.insert(*classes.begin());
  }
  EXPECT_EQ(all.size(), 6u);
}

}  // namespace meshswap::gen::test
