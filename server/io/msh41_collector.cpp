// Msh41Collector::finish: the fallback rules, then the entities and physical groups.
#include "io/msh41_collector.hpp"

#include <algorithm>
#include <set>

namespace meshswap::io::detail {
namespace {

/// The dimension of a supported element type (gmsh's numbers), or -1.
int type_dimension(int type) {
  switch (type) {
    case 15: return 0;  // point
    case 1: return 1;   // line
    case 2: return 2;   // triangle
    case 4: return 3;   // tetrahedron
    default: return -1;
  }
}

bool has_repeats(std::vector<int> tags) {
  std::sort(tags.begin(), tags.end());
  return std::adjacent_find(tags.begin(), tags.end()) != tags.end();
}

}  // namespace

/// The listed entities, or nullopt if one is listed twice.
std::optional<std::set<ModelRef>> Msh41Collector::listed_once() const {
  std::set<ModelRef> refs;
  for (const auto& e : listed_)
    if (!refs.insert(e.ref).second) return std::nullopt;
  return refs;
}

bool Msh41Collector::entities_usable(const std::set<ModelRef>& refs) const {
  for (const auto& e : listed_) {
    if (has_repeats(e.physicals)) return false;
    if (std::any_of(e.physicals.begin(), e.physicals.end(), [](int p) { return p < 1; })) return false;
    for (const int b : e.bounding)
      if (!refs.contains({e.ref.dim - 1, b})) return false;
  }
  for (const auto& [piece, parent] : model_.parents)
    if (!refs.contains(parent) || model_.parents.contains(parent)) return false;
  return true;
}

bool Msh41Collector::blocks_usable(const std::set<ModelRef>& refs) const {
  for (const auto& b : model_.blocks)
    if (type_dimension(b.type) != b.entity.dim || !refs.contains(b.entity)) return false;
  for (std::size_t i = 0; i < model_.node_entity.size(); ++i)
    if (i == 0 || model_.node_entity[i] != model_.node_entity[i - 1])
      if (!refs.contains(model_.node_entity[i])) return false;
  return true;
}

void Msh41Collector::build_model() {
  std::map<std::pair<int, int>, std::vector<int>> groups;
  for (const auto& e : listed_) {
    model_.entities.push_back({e.ref, "", e.bounding});
    for (const int p : e.physicals) groups[{e.ref.dim, p}].push_back(e.ref.tag);
  }
  for (auto& [key, tags] : groups) {
    const auto name = names_.find(key);
    model_.physicals.push_back({key.first, key.second, name == names_.end() ? "" : name->second, std::move(tags)});
  }
}

std::optional<GmshModel> Msh41Collector::finish() {
  if (!usable_ || !entities_seen_) return std::nullopt;
  const auto refs = listed_once();
  if (!refs || !entities_usable(*refs) || !blocks_usable(*refs)) return std::nullopt;
  build_model();
  return std::move(model_);
}

}  // namespace meshswap::io::detail
