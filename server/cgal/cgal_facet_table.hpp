#pragma once
// FacetTable: numbers for the facets of a database that stores none (CGAL's), for the IDL's
// handles (cgal_handles.hpp). A facet is numbered the first time one asks of it; its number
// is retired when the facet is deleted and never given again, so a facet made later on the
// same vertices gets a new one. Face: a key compared (==) and hashed by its vertices.
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace meshswap::cgal {

template <typename Face>
class FacetTable {
 public:
  /// The facet's number, given now if it has none.
  std::uint64_t number(const Face& f) {
    const auto [it, added] = number_of_.try_emplace(f, faces_.size());
    if (added) {
      faces_.push_back(f);
      retired_.push_back(0);
    }
    return it->second;
  }
  /// The live facet of the number (its key as first numbered), if any.
  std::optional<Face> live(std::uint64_t n) const {
    if (n >= faces_.size() || retired_[n] != 0) return std::nullopt;
    return faces_[n];
  }
  /// The facet is deleted: its number, if it has one, is retired.
  void retire(const Face& f) {
    if (const auto it = number_of_.find(f); it != number_of_.end()) {
      retired_[it->second] = 1;
      number_of_.erase(it);
    }
  }

 private:
  std::vector<Face> faces_;                         // by number
  std::vector<std::uint8_t> retired_;               // by number
  std::unordered_map<Face, std::uint64_t> number_of_;  // live facets that have a number
};

}  // namespace meshswap::cgal
