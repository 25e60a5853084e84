#pragma once
// What a swap must keep, measured on a mesh as flat arrays (io::MeshData) without the code
// under test: from the cells alone, the boundary facets (on one cell) and interface facets
// (on two cells of different regions) are found, their classification looked up among the
// listed facets, and the volumes, areas and orientations computed with plain arithmetic and
// the exact predicates.
#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::testing {

using FacetKey = std::array<std::uint32_t, 3>;  // sorted vertex indices; 2D: the third is ~0u

struct MeshInvariants {
  int dim = 0;
  std::vector<double> xyz;
  std::vector<io::ModelRef> vertex_class;
  double total_volume = 0;                           // area in 2D
  std::map<io::ModelRef, double> region_volume;
  std::map<io::ModelRef, std::size_t> region_cells;
  std::set<std::pair<FacetKey, io::ModelRef>> boundary;  // facet, its model face
  // facet, its model face, the regions on its two sides (the smaller first)
  std::set<std::tuple<FacetKey, io::ModelRef, io::ModelRef, io::ModelRef>> interfaces;
  // per model face of the boundary: total area, the sum of outward area vectors, its vertices
  std::map<io::ModelRef, double> face_area;
  std::map<io::ModelRef, std::array<double, 3>> face_vector_area;
  std::map<io::ModelRef, std::set<std::uint32_t>> face_vertices;
  // broken invariants found on the way: inverted or flat cells, boundary or interface facets
  // not listed or not on a model face, facets on three cells, classes not in the model
  std::vector<std::string> problems;
};

MeshInvariants invariants_of(const io::MeshData& mesh);

/// Every difference between before and after that a swap must not make, one line each.
/// fixed_boundary: the boundary facets must be the same facets (2D always; 3D unless the
/// boundary is mutable); otherwise each model face must keep its area, its area vector and its
/// vertices. Volumes within relative 1e-12.
std::vector<std::string> swap_broke(const MeshInvariants& before, const MeshInvariants& after, bool fixed_boundary);

}  // namespace meshswap::testing
