#include "random_meshes.hpp"

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "gen/random_cube.hpp"
#include "geometry/predicates.hpp"
#include "io/infer_classification.hpp"

namespace meshswap::testing {
namespace {

/// A uniform double in [lo, hi) from the engine's bits (the same on every platform).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1p-53;
}

/// Cells whose centroid c has n . c > offset go to region (dim, 2); the model gets the region.
void split_regions(io::MeshData& mesh, std::mt19937_64& rng) {
  const auto n = static_cast<std::size_t>(mesh.dim + 1);
  std::array<double, 3> normal{uniform(rng, -1, 1), uniform(rng, -1, 1), mesh.dim == 3 ? uniform(rng, -1, 1) : 0.0};
  const double offset = uniform(rng, -0.3, 0.3);
  std::size_t moved = 0;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    double side = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double* x = &mesh.xyz[3 * mesh.cells[n * c + j]];
      side += (normal[0] * x[0] + normal[1] * x[1] + normal[2] * x[2]) / static_cast<double>(n);
    }
    if (side > offset) {
      mesh.cell_class[c] = {mesh.dim, 2};
      ++moved;
    }
  }
  if (moved == 0 || moved == mesh.cell_count()) throw std::logic_error("the random plane missed the mesh");
  mesh.model.push_back({{mesh.dim, 2}, "second", {}});
}

/// Forgets the classification below the cells and infers it again from the cells' regions.
void classify(io::MeshData& mesh) {
  mesh.facets.clear();
  mesh.facet_class.clear();
  mesh.lower.clear();
  mesh.physicals.clear();
  std::erase_if(mesh.model, [&](const io::ModelEntity& e) { return e.ref.dim < mesh.dim; });
  io::infer_boundary_classification(mesh);
}

}  // namespace

io::MeshData random_cube_mesh(std::uint64_t seed, int regions, std::size_t max_points) {
  std::mt19937_64 rng(seed);
  const std::size_t points = 20 + rng() % (std::max<std::size_t>(max_points, 20) - 19);
  io::MeshData mesh = gen::random_cube(points, rng());
  if (regions == 2) split_regions(mesh, rng);
  classify(mesh);
  return mesh;
}

io::MeshData random_square_mesh(std::uint64_t seed, int regions) {
  std::mt19937_64 rng(seed);
  const int nx = 3 + static_cast<int>(rng() % 28), ny = 3 + static_cast<int>(rng() % 28);
  const double hx = 2.0 / nx, hy = 2.0 / ny;
  io::MeshData mesh;
  mesh.dim = 2;
  auto vertex_at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      double x = -1 + i * hx, y = -1 + j * hy;
      // Interior vertices move by up to 0.12 of a cell each way, so every triangle of the
      // grid stays positive: det >= (1 - 0.24)^2 - 0.24 (1 + 0.24) > 0 in cell units
      // (checked below). The random diagonals make the mesh poor enough to swap.
      if (i > 0 && i < nx && j > 0 && j < ny) {
        x += uniform(rng, -0.12, 0.12) * hx;
        y += uniform(rng, -0.12, 0.12) * hy;
      }
      mesh.xyz.insert(mesh.xyz.end(), {x, y, 0.0});
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::uint32_t a = vertex_at(i, j), b = vertex_at(i + 1, j), c = vertex_at(i + 1, j + 1), d = vertex_at(i, j + 1);
      if (rng() % 2) mesh.cells.insert(mesh.cells.end(), {a, b, c, a, c, d});
      else mesh.cells.insert(mesh.cells.end(), {a, b, d, b, c, d});
    }
  }
  for (std::size_t t = 0; t < mesh.cell_count(); ++t) {
    const std::uint32_t* v = &mesh.cells[3 * t];
    if (geom::orient2d(&mesh.xyz[3 * v[0]], &mesh.xyz[3 * v[1]], &mesh.xyz[3 * v[2]]) <= 0)
      throw std::logic_error("random_square_mesh made a triangle that is not positive");
  }
  mesh.vertex_class.assign(mesh.vertex_count(), io::ModelRef{2, 1});
  mesh.cell_class.assign(mesh.cell_count(), io::ModelRef{2, 1});
  mesh.model.push_back({{2, 1}, "first", {}});
  if (regions == 2) split_regions(mesh, rng);
  classify(mesh);
  return mesh;
}

std::string describe(const io::MeshData& mesh) {
  std::set<io::ModelRef> regions(mesh.cell_class.begin(), mesh.cell_class.end());
  return std::to_string(mesh.dim) + "D, " + std::to_string(regions.size()) + " region(s), " +
         std::to_string(mesh.vertex_count()) + " vertices, " + std::to_string(mesh.cell_count()) + " cells, " +
         std::to_string(mesh.facet_count()) + " listed facets";
}

}  // namespace meshswap::testing
