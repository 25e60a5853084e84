#include "swap3d/face_removal.hpp"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <limits>

#include "geometry/predicates.hpp"

namespace meshswap::swap {
namespace {

// For each tree face i and each edge k not towards its parent: best(i, k), the best worst
// quality of the new tets on the far side of the edge, whether the edge stays on G's boundary
// (the tet (w, u, p, q)) or the face across it joins G (the best of that face's other two
// edges); std::nullopt when neither is valid. crosses(i, k): the face across joins G.
struct EdgeChoice {
  std::optional<double> best;
  bool crosses = false;
};

class FaceRemovalSearch {
 public:
  explicit FaceRemovalSearch(const FaceRemovalProblem& p) : p_(p), choice_(p.tree.size()) {}

  // Leaves first: every face's children have larger indices.
  std::optional<double> run() {
    for (std::size_t i = p_.tree.size(); i-- > 0;) {
      for (int k = 0; k < 3; ++k) {
        if (next(i, k) != SandwichTriangle::kParent) choice_[i][static_cast<std::size_t>(k)] = decide(i, k);
      }
    }
    return beyond(0);
  }

  void collect(std::size_t i, FaceRemovalChoice& out) const {
    out.faces.push_back(static_cast<int>(i));
    const auto& t = p_.tree[i];
    for (int k = 0; k < 3; ++k) {
      const int j = next(i, k);
      if (j == SandwichTriangle::kParent) continue;
      if (choice_[i][static_cast<std::size_t>(k)].crosses) {
        collect(static_cast<std::size_t>(j), out);
      } else {
        out.edges.push_back({t.v[static_cast<std::size_t>(k)], t.v[static_cast<std::size_t>((k + 1) % 3)]});
      }
    }
  }

 private:
  int next(std::size_t i, int k) const { return p_.tree[i].next[static_cast<std::size_t>(k)]; }

  EdgeChoice decide(std::size_t i, int k) const {
    const auto& t = p_.tree[i];
    EdgeChoice c{stays(t.v[static_cast<std::size_t>(k)], t.v[static_cast<std::size_t>((k + 1) % 3)]), false};
    const int j = next(i, k);
    if (j == SandwichTriangle::kNone) return c;
    assert(static_cast<std::size_t>(j) > i);
    const auto across = beyond(static_cast<std::size_t>(j));
    if (across && (!c.best || *across > *c.best)) c = {across, true};
    return c;
  }

  // The new tet (w, u, p, q) of a boundary edge: its quality, if positive and wanted.
  std::optional<double> stays(int p, int q) const {
    const Point& a = p_.points[static_cast<std::size_t>(p)];
    const Point& b = p_.points[static_cast<std::size_t>(q)];
    if (geom::orient3d(p_.w.data(), p_.u.data(), a.data(), b.data()) <= 0) return std::nullopt;
    const double quality = p_.quality(p_.w, p_.u, a, b);
    if (p_.must_beat && !(quality > *p_.must_beat)) return std::nullopt;
    return quality;
  }

  // Face i in G: the worst of its edges' best choices (but the one towards its parent).
  std::optional<double> beyond(std::size_t i) const {
    double worst = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      if (next(i, k) == SandwichTriangle::kParent) continue;
      const auto& c = choice_[i][static_cast<std::size_t>(k)];
      if (!c.best) return std::nullopt;
      worst = std::min(worst, *c.best);
    }
    return worst;
  }

  const FaceRemovalProblem& p_;
  std::vector<std::array<EdgeChoice, 3>> choice_;
};

// G's boundary (|G| + 2 edges, as for any set of faces connected across edges without a
// cycle) passes each of its vertices once.
bool boundary_is_simple(const FaceRemovalChoice& c) {
  std::vector<int> starts;
  starts.reserve(c.edges.size());
  for (const auto& e : c.edges) starts.push_back(e[0]);
  std::sort(starts.begin(), starts.end());
  return std::adjacent_find(starts.begin(), starts.end()) == starts.end();
}

}  // namespace

std::optional<FaceRemovalChoice> best_face_removal(const FaceRemovalProblem& p) {
  assert(!p.tree.empty());
  FaceRemovalSearch search(p);
  const auto worst = search.run();
  if (!worst) return std::nullopt;
  FaceRemovalChoice out{{}, {}, *worst};
  search.collect(0, out);
  std::sort(out.faces.begin(), out.faces.end());
  if (!boundary_is_simple(out)) return std::nullopt;
  return out;
}

}  // namespace meshswap::swap
