#pragma once
// CGAL holds a model entity as a small int (a subdomain, surface patch or model edge index,
// 0 for none); ModelNumbers numbers the mesh's model entities 1, 2, 3 ... in order of first
// use, and keeps the table back to them (number - 1 -> entity) for the way out.
#include <map>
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

}  // namespace meshswap::cgal
