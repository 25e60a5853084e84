// The plugin's meshing call: a GmshShape (io/gmsh_shape.hpp) built with OpenCASCADE, its
// physical groups named, meshed into triangles and copied out.
#include <gmsh.h>

#include <string>
#include <vector>

#include "gmsh_plugin.hpp"
#include "gmsh_scopes.hpp"

namespace meshswap::gmsh_plugin {
namespace {

using io::GmshShape;

void add_group(int dim, const std::vector<int>& tags, const std::string& name) {
  const int group = gmsh::model::addPhysicalGroup(dim, tags);
  gmsh::model::setPhysicalName(dim, group, name);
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

void build_square_minus_disk(const GmshShape& shape) {
  const double s = shape.half_side;
  const int square = gmsh::model::occ::addRectangle(-s, -s, 0, 2 * s, 2 * s);
  const int disk = gmsh::model::occ::addDisk(0, 0, 0, shape.radius, shape.radius);
  gmsh::vectorpair result;
  std::vector<gmsh::vectorpair> result_map;
  gmsh::model::occ::cut({{2, square}}, {{2, disk}}, result, result_map);
  gmsh::model::occ::synchronize();
  const int surface = result.at(0).second;
  std::vector<int> outer, hole;
  for (const int curve : curves_of(surface)) (within_radius(curve, shape.radius) ? hole : outer).push_back(curve);
  add_group(2, {surface}, "domain");
  add_group(1, outer, "outer");
  add_group(1, hole, "hole");
}

void build_disk(const GmshShape& shape) {
  const int disk = gmsh::model::occ::addDisk(0, 0, 0, shape.radius, shape.radius);
  gmsh::model::occ::synchronize();
  add_group(2, {disk}, "domain");
  add_group(1, curves_of(disk), "outer");
}

}  // namespace

GmshModel mesh_shape(const GmshShape& shape) {
  const OptionScope options{
      {"General.NumThreads", 1},
      {"Mesh.MaxNumThreads2D", 1},
      {"Mesh.Algorithm", 6},  // Frontal-Delaunay
      {"Mesh.MeshSizeMin", shape.size},
      {"Mesh.MeshSizeMax", shape.size},
      {"Mesh.MeshSizeFromCurvature", 0},
      {"Mesh.MeshSizeFromPoints", 0},
      {"Mesh.ElementOrder", 1},
      {"Mesh.RandomSeed", static_cast<double>(shape.seed % 2147483647u)},
  };
  const ModelScope model("meshswap shape");
  if (shape.kind == GmshShape::Kind::square_minus_disk) {
    build_square_minus_disk(shape);
  } else {
    build_disk(shape);
  }
  gmsh::model::mesh::generate(2);
  return copy_current_model();
}

}  // namespace meshswap::gmsh_plugin
