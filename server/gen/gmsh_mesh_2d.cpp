#include "gen/gmsh_mesh_2d.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include "geometry/predicates.hpp"

namespace meshswap::gen {
namespace {

constexpr int kPoint = 15, kLine = 1, kTriangle = 2;  // gmsh element types
constexpr double kPlanarTolerance = 1e-12;

using NodeIndex = std::unordered_map<std::size_t, std::uint32_t>;

std::string where(int dim, int tag) {
  return "(" + std::to_string(dim) + ", " + std::to_string(tag) + ")";
}

std::vector<int> boundary_tags(int dim, int tag) {
  if (dim == 0) return {};
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({{dim, tag}}, boundary, /*combined=*/false, /*oriented=*/false);
  std::vector<int> tags;
  for (const auto& [d, t] : boundary) tags.push_back(std::abs(t));
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  return tags;
}

void add_model(const gmsh::vectorpair& entities, io::MeshData& out) {
  for (const auto& [dim, tag] : entities) {
    std::string name;
    gmsh::model::getEntityName(dim, tag, name);
    out.model.push_back({{dim, tag}, name, boundary_tags(dim, tag)});
  }
}

void add_nodes(const gmsh::vectorpair& entities, io::MeshData& out, NodeIndex& index) {
  for (const auto& [dim, tag] : entities) {
    std::vector<std::size_t> tags;
    std::vector<double> coord, parametric;
    gmsh::model::mesh::getNodes(tags, coord, parametric, dim, tag, /*includeBoundary=*/false,
                                /*returnParametricCoord=*/false);
    for (std::size_t k = 0; k < tags.size(); ++k) {
      if (std::abs(coord[3 * k + 2]) > kPlanarTolerance) {
        throw std::runtime_error("gmsh mesh: node " + std::to_string(tags[k]) + " on entity " +
                                 where(dim, tag) + " is not in the plane z = 0");
      }
      index.emplace(tags[k], static_cast<std::uint32_t>(out.vertex_count()));
      out.xyz.insert(out.xyz.end(), {coord[3 * k], coord[3 * k + 1], 0.0});
      out.vertex_class.push_back({dim, tag});
    }
  }
}

// The elements of one type on entity (dim, tag), as vertex indices.
std::vector<std::uint32_t> elements(int type, int dim, int tag, const NodeIndex& index) {
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, node_tags;
  gmsh::model::mesh::getElements(types, element_tags, node_tags, dim, tag);
  std::vector<std::uint32_t> out;
  for (std::size_t k = 0; k < types.size(); ++k) {
    if (types[k] != type) {
      throw std::runtime_error("gmsh mesh: entity " + where(dim, tag) + " holds elements of type " +
                               std::to_string(types[k]) + ", expected " + std::to_string(type));
    }
    for (const std::size_t node : node_tags[k]) out.push_back(index.at(node));
  }
  return out;
}

void add_triangles(int tag, const NodeIndex& index, io::MeshData& out) {
  std::vector<std::uint32_t> tris = elements(kTriangle, 2, tag, index);
  for (std::size_t k = 0; k < tris.size(); k += 3) {
    const int turn = geom::orient2d(&out.xyz[3 * tris[k]], &out.xyz[3 * tris[k + 1]],
                                    &out.xyz[3 * tris[k + 2]]);
    if (turn == 0) throw std::runtime_error("gmsh mesh: flat triangle on surface " + where(2, tag));
    if (turn < 0) std::swap(tris[k + 1], tris[k + 2]);
    out.cells.insert(out.cells.end(), &tris[k], &tris[k] + 3);
    out.cell_class.push_back({2, tag});
  }
}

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

void add_elements(const gmsh::vectorpair& entities, const NodeIndex& index, io::MeshData& out) {
  io::LowerElements points{0, {}, {}};
  for (const auto& [dim, tag] : entities) {
    if (dim == 2) add_triangles(tag, index, out);
    if (dim == 1) {
      const std::vector<std::uint32_t> lines = elements(kLine, 1, tag, index);
      out.facets.insert(out.facets.end(), lines.begin(), lines.end());
      out.facet_class.insert(out.facet_class.end(), lines.size() / 2, io::ModelRef{1, tag});
    }
    if (dim == 0) {
      const std::vector<std::uint32_t> ps = elements(kPoint, 0, tag, index);
      points.vertices.insert(points.vertices.end(), ps.begin(), ps.end());
      points.classes.insert(points.classes.end(), ps.size(), io::ModelRef{0, tag});
    }
  }
  direct_facets(out);
  if (!points.vertices.empty()) out.lower.push_back(std::move(points));
}

void add_physicals(io::MeshData& out) {
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  std::sort(groups.begin(), groups.end());
  for (const auto& [dim, tag] : groups) {
    io::PhysicalGroup group{dim, tag, "", {}};
    gmsh::model::getPhysicalName(dim, tag, group.name);
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, group.entity_tags);
    out.physicals.push_back(std::move(group));
  }
}

}  // namespace

io::MeshData mesh_data_from_gmsh_2d() {
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities);
  std::sort(entities.begin(), entities.end());
  if (!entities.empty() && entities.back().first > 2) {
    throw std::runtime_error("gmsh mesh: entity " + where(entities.back().first, entities.back().second) +
                             " is a volume; expected a 2D model");
  }
  io::MeshData out;
  out.dim = 2;
  NodeIndex index;
  add_model(entities, out);
  add_nodes(entities, out, index);
  add_elements(entities, index, out);
  add_physicals(out);
  return out;
}

}  // namespace meshswap::gen
