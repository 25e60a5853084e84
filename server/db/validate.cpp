// MeshDb::problems(): every invariant of the database checked from scratch — conformity,
// orientation, at most two cells per facet, adjacency symmetry, classification. Tests call it
// after every mutation; it is O(size), never on a hot path.
#include <algorithm>
#include <string>

#include "db/mesh_db.hpp"
#include "geometry/predicates.hpp"

namespace meshswap::db {
namespace {

constexpr std::size_t kMaxProblems = 100;

void report(std::vector<std::string>& out, std::string message) {
  if (out.size() < kMaxProblems) out.push_back(std::move(message));
  else if (out.size() == kMaxProblems) out.push_back("... (further problems not listed)");
}

std::string cell_name(std::uint32_t c) { return "cell " + std::to_string(c); }
std::string facet_name(std::uint32_t f) { return "facet " + std::to_string(f); }

bool same_set(const std::uint32_t* a, const std::uint32_t* b, int n) {
  return std::is_permutation(a, a + n, b);
}

}  // namespace

std::vector<std::string> MeshDb::problems() const {
  std::vector<std::string> out;
  facet_index();  // rebuilt first if it lapsed: the facet checks look facets up in it, duplicates included
  problems_of_cells(out);
  problems_of_facets(out);
  problems_of_vertices(out);
  if (facet_index().size() != fslots_.live_count()) {
    report(out, "facet index holds " + std::to_string(facet_index().size()) + " facets, mesh has " +
                    std::to_string(fslots_.live_count()));
  }
  return out;
}

void MeshDb::problems_of_cells(std::vector<std::string>& out) const {
  const int n = dim_ + 1;
  for (std::uint32_t c = 0; c < cslots_.size(); ++c) {
    if (!cslots_.live(c)) continue;
    const auto& cv = cverts_[c];
    bool vertices_ok = true;
    for (int i = 0; i < n; ++i) {
      const std::uint32_t v = cv[static_cast<std::size_t>(i)];
      if (!vslots_.live(v)) {
        report(out, cell_name(c) + " names dead vertex " + std::to_string(v));
        vertices_ok = false;
      } else if (std::count(vcells_[v].begin(), vcells_[v].end(), c) != 1) {
        report(out, "vertex " + std::to_string(v) + " does not list " + cell_name(c) + " exactly once");
      }
      for (int j = 0; j < i; ++j) {
        if (cv[static_cast<std::size_t>(j)] == v) report(out, cell_name(c) + " repeats vertex " + std::to_string(v));
      }
    }
    if (vertices_ok && orientation_of(cv.data()) <= 0) report(out, cell_name(c) + " is inverted or flat");
    for (int i = 0; i < n; ++i) {
      const std::uint32_t f = cfacets_[c][static_cast<std::size_t>(i)];
      if (!fslots_.live(f)) {
        report(out, cell_name(c) + " names dead facet " + std::to_string(f));
        continue;
      }
      const auto expected = facet_of_cell(dim_, cv, i);
      if (!same_set(expected.data(), fverts_[f].data(), dim_)) {
        report(out, cell_name(c) + ": facet " + std::to_string(i) + " has other vertices than the cell");
      }
      if (fcells_[f][0] != c && fcells_[f][1] != c) report(out, facet_name(f) + " does not list " + cell_name(c));
    }
    if (!model_.valid(ccls_[c]) || model_.dim_of(ccls_[c]) != dim_) {
      report(out, cell_name(c) + " is not classified on a model region");
    }
  }
}

void MeshDb::problems_of_facets(std::vector<std::string>& out) const {
  std::vector<std::uint32_t> uses(vslots_.size(), 0);
  std::uint32_t cell_less = 0;
  constexpr std::uint32_t kAhead = 8;  // facets: the index's entry for facet f + kAhead is fetched
  for (std::uint32_t f = 0; f < fslots_.size(); ++f) {
    if (f + kAhead < fslots_.size() && facet_index_current_) {
      facet_index_.prefetch(FacetIndex::key_of(fverts_[f + kAhead].data(), dim_));
    }
    if (!fslots_.live(f)) continue;
    const auto& fv = fverts_[f];
    for (int i = 0; i < dim_; ++i) {
      const std::uint32_t v = fv[static_cast<std::size_t>(i)];
      if (v < uses.size()) ++uses[v];
      if (!vslots_.live(v)) report(out, facet_name(f) + " names dead vertex " + std::to_string(v));
    }
    if (find_facet(fv.data()) != f) report(out, facet_name(f) + " is not found by its vertices (duplicate?)");
    const auto& side = fcells_[f];
    if (side[0] == kNone && side[1] != kNone) report(out, facet_name(f) + " has a second cell but no first");
    if (side[0] == kNone) ++cell_less;
    std::uint32_t cells[2];
    int count = 0;
    for (std::uint32_t c : side) {
      if (c == kNone) continue;
      if (!cslots_.live(c)) {
        report(out, facet_name(f) + " lists dead cell " + std::to_string(c));
        continue;
      }
      const auto& cf = cfacets_[c];
      if (std::find(cf.begin(), cf.begin() + dim_ + 1, f) == cf.begin() + dim_ + 1) {
        report(out, cell_name(c) + " does not list " + facet_name(f));
        continue;
      }
      cells[count++] = c;
    }
    if (count == 2) {
      // The two cells lie strictly on opposite sides of the facet.
      auto side_of = [&](std::uint32_t c) {
        const auto& cv = cverts_[c];
        std::uint32_t opposite = kNone;
        for (int i = 0; i <= dim_; ++i) {
          if (cfacets_[c][static_cast<std::size_t>(i)] == f) opposite = cv[static_cast<std::size_t>(i)];
        }
        const std::uint32_t v[4] = {fv[0], fv[1], dim_ == 3 ? fv[2] : opposite, opposite};
        return orientation_of(v);
      };
      if (side_of(cells[0]) * side_of(cells[1]) >= 0) {
        report(out, facet_name(f) + ": its two cells are not on opposite sides");
      }
    }
    const ModelIndex cls = fcls_[f];
    if (!model_.valid(cls)) {
      report(out, facet_name(f) + " is not classified");
      continue;
    }
    const int cls_dim = model_.dim_of(cls);
    const bool interface = count == 1 || (count == 2 && ccls_[cells[0]] != ccls_[cells[1]]);
    if (interface && cls_dim != dim_ - 1) {
      report(out, facet_name(f) + " is on the boundary or an interface but not classified on a model " +
                      (dim_ == 3 ? "face" : "edge"));
    }
    if (count == 2 && !interface && cls_dim == dim_ && cls != ccls_[cells[0]]) {
      report(out, facet_name(f) + " is classified on another region than its cells");
    }
    if (cls_dim == dim_ - 1) {
      for (int k = 0; k < count; ++k) {
        if (!model_.valid(ccls_[cells[k]])) continue;  // an unclassified cell is reported with the cells
        const auto bounds = model_.boundary(ccls_[cells[k]]);
        if (!bounds.empty() && std::find(bounds.begin(), bounds.end(), cls) == bounds.end()) {
          report(out, facet_name(f) + " is on a model entity that does not bound the region of " +
                          cell_name(cells[k]));
        }
      }
    }
  }
  for (std::uint32_t v = 0; v < vslots_.size(); ++v) {
    if (vslots_.live(v) && uses[v] != vfacet_uses_[v]) report(out, "vertex " + std::to_string(v) + ": facet count is off");
  }
  if (cell_less != cell_less_facets_) {
    report(out, std::to_string(cell_less) + " facets are on no cell, the count says " + std::to_string(cell_less_facets_));
  }
}

void MeshDb::problems_of_vertices(std::vector<std::string>& out) const {
  for (std::uint32_t v = 0; v < vslots_.size(); ++v) {
    if (!vslots_.live(v)) continue;
    for (std::uint32_t c : vcells_[v]) {
      const bool contains =
          cslots_.live(c) && std::find(cverts_[c].begin(), cverts_[c].begin() + dim_ + 1, v) != cverts_[c].begin() + dim_ + 1;
      if (!contains) report(out, "vertex " + std::to_string(v) + " lists " + cell_name(c) + " which does not contain it");
    }
    if (!model_.valid(vcls_[v]) || model_.dim_of(vcls_[v]) > dim_) {
      report(out, "vertex " + std::to_string(v) + " is not classified");
    }
  }
}

}  // namespace meshswap::db
