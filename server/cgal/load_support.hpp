#pragma once
// What the CGAL loaders (cgal_mesh_2.cpp, cgal_mesh_3.cpp) share.
//
// ModelNumbers: CGAL holds a model entity as a small int (a subdomain, surface patch or model
// edge index, 0 for none); the mesh's model entities are numbered 1, 2, 3 ... in order of
// first use, with the table back to them (number - 1 -> entity) for the way out.
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::cgal {

class ModelNumbers {
 public:
  explicit ModelNumbers(std::vector<io::ModelRef>& table) : table_(table) {}
  int number_of(const io::ModelRef& ref) {
    const auto [it, added] = known_.emplace(ref, static_cast<int>(table_.size()) + 1);
    if (added) table_.push_back(ref);
    return it->second;
  }

 private:
  std::vector<io::ModelRef>& table_;
  std::map<io::ModelRef, int> known_;
};

/// What CGAL does not hold of a mesh, kept beside it for the way out: its dimension, the
/// vertices' classification, the lower elements, the model and the physical groups.
inline io::MeshData what_cgal_does_not_hold(const io::MeshData& data) {
  io::MeshData rest;
  rest.dim = data.dim;
  rest.vertex_class = data.vertex_class;
  rest.lower = data.lower;
  rest.model = data.model;
  rest.physicals = data.physicals;
  return rest;
}

/// CGAL's multi-line failure message on one line.
inline std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace meshswap::cgal
