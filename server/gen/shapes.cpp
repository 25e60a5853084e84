#include "gen/shapes.hpp"

#include <gmsh.h>

#include <algorithm>
#include <initializer_list>
#include <unordered_map>
#include <string>
#include <utility>
#include <vector>

#include "io/gmsh_session.hpp"
#include "io/mesh_io.hpp"

namespace meshswap::gen {
namespace {

// Mesh sizes for about 4,300 and 14,500 triangles: first from count = area / (h^2 sqrt(3) / 4)
// (equilateral triangles of side h), then tuned on gmsh 4.8.4's counts.
constexpr double kHoleSize = 0.0425;
constexpr double kCircleSize = 0.0225;

// Sets gmsh options for its lifetime and puts the old values back.
class OptionScope {
 public:
  OptionScope(std::initializer_list<std::pair<const char*, double>> values) {
    for (const auto& [name, value] : values) {
      double old = 0;
      gmsh::option::getNumber(name, old);
      saved_.emplace_back(name, old);
      gmsh::option::setNumber(name, value);
    }
  }
  ~OptionScope() {
    for (const auto& [name, value] : saved_) gmsh::option::setNumber(name, value);
  }
  OptionScope(const OptionScope&) = delete;
  OptionScope& operator=(const OptionScope&) = delete;

 private:
  std::vector<std::pair<std::string, double>> saved_;
};

// A gmsh model of our own, current while this lives, removed afterwards.
class ModelScope {
 public:
  explicit ModelScope(const std::string& name) { gmsh::model::add(name); }
  ~ModelScope() { gmsh::model::remove(); }
  ModelScope(const ModelScope&) = delete;
  ModelScope& operator=(const ModelScope&) = delete;
};

int add_group(int dim, const std::vector<int>& tags, const std::string& name) {
  const int group = gmsh::model::addPhysicalGroup(dim, tags);
  gmsh::model::setPhysicalName(dim, group, name);
  return group;
}

std::vector<int> curves_of(int surface) {
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({{2, surface}}, boundary, /*combined=*/false, /*oriented=*/false);
  std::vector<int> tags;
  for (const auto& [dim, tag] : boundary) tags.push_back(tag < 0 ? -tag : tag);
  return tags;
}

// True for a curve inside the disk of radius r at the origin (its bounding box is).
bool within_radius(int curve, double r) {
  double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
  gmsh::model::getBoundingBox(1, curve, x0, y0, z0, x1, y1, z1);
  const double slack = 1e-6;
  return x0 >= -r - slack && x1 <= r + slack && y0 >= -r - slack && y1 <= r + slack;
}

// Builds the geometry and its physical groups with `build`,
// meshes it and reads it back.
std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}

// Directs every facet (a, b) as it occurs in the first triangle that has it, a -> b
// counter-clockwise, so that triangle is on its left.
void direct_facets(io::MeshData& out) {
  std::unordered_map<std::uint64_t, std::size_t> facet_of;
  for (std::size_t f = 0; f < out.facet_count(); ++f) facet_of.emplace(edge_key(out.facets[2 * f], out.facets[2 * f + 1]), f);
  std::vector<bool> directed(out.facet_count(), false);
  for (std::size_t k = 0; k < out.cells.size(); k += 3) {
    for (std::size_t j = 0; j < 3; ++j) {
      const std::uint32_t a = out.cells[k + j], b = out.cells[k + (j + 1) % 3];
      const auto it = facet_of.find(edge_key(a, b));
      if (it == facet_of.end() || directed[it->second]) continue;
      out.facets[2 * it->second] = a;
      out.facets[2 * it->second + 1] = b;
      directed[it->second] = true;
    }
  }
}

template <typename Build>
io::MeshData mesh_2d(const std::string& name, double size, std::uint64_t seed, Build build) {
  io::GmshSession session;
  const OptionScope options{
      {"General.NumThreads", 1},
      {"Mesh.MaxNumThreads2D", 1},
      {"Mesh.Algorithm", 6},  // Frontal-Delaunay
      {"Mesh.MeshSizeMin", size},
      {"Mesh.MeshSizeMax", size},
      {"Mesh.MeshSizeFromCurvature", 0},
      {"Mesh.MeshSizeFromPoints", 0},
      {"Mesh.ElementOrder", 1},
      {"Mesh.RandomSeed", static_cast<double>(seed % 2147483647u)},
  };
  const ModelScope model(name);
  build();
  gmsh::model::mesh::generate(2);
  io::MeshData mesh = io::mesh_from_gmsh_model(name + " mesh (gmsh)");
  direct_facets(mesh);
  return mesh;
}

void build_hole() {
  const double s = kHoleHalfSide;
  const int square = gmsh::model::occ::addRectangle(-s, -s, 0, 2 * s, 2 * s);
  const int disk = gmsh::model::occ::addDisk(0, 0, 0, kHoleRadius, kHoleRadius);
  gmsh::vectorpair result;
  std::vector<gmsh::vectorpair> result_map;
  gmsh::model::occ::cut({{2, square}}, {{2, disk}}, result, result_map);
  gmsh::model::occ::synchronize();
  const int surface = result.at(0).second;
  std::vector<int> outer, hole;
  for (const int curve : curves_of(surface)) {
    (within_radius(curve, kHoleRadius) ? hole : outer).push_back(curve);
  }
  add_group(2, {surface}, "domain");
  add_group(1, outer, "outer");
  add_group(1, hole, "hole");
}

void build_circle() {
  const int disk = gmsh::model::occ::addDisk(0, 0, 0, kCircleRadius, kCircleRadius);
  gmsh::model::occ::synchronize();
  add_group(2, {disk}, "domain");
  add_group(1, curves_of(disk), "outer");
}

}  // namespace

io::MeshData hole_mesh(std::uint64_t seed) { return mesh_2d("hole", kHoleSize, seed, build_hole); }

io::MeshData circle_mesh(std::uint64_t seed) {
  return mesh_2d("circle", kCircleSize, seed, build_circle);
}

}  // namespace meshswap::gen
