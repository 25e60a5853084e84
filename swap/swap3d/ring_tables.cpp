#include "swap3d/ring_tables.hpp"

#include <algorithm>
#include <cassert>
#include <cstddef>

namespace meshswap::swap {
namespace {

using Triangles = std::vector<std::array<int, 3>>;

/// Every triangulation of the sub-polygon r_i .. r_j (closed by the edge (i, j)): the
/// triangle on that edge, (i, k, j), and triangulations of r_i .. r_k and r_k .. r_j.
std::vector<Triangles> triangulations_of(int i, int j) {
  if (j - i < 2) return {Triangles{}};
  std::vector<Triangles> out;
  for (int k = i + 1; k < j; ++k) {
    const auto left = triangulations_of(i, k);
    const auto right = triangulations_of(k, j);
    for (const auto& l : left) {
      for (const auto& r : right) {
        Triangles t = l;
        t.insert(t.end(), r.begin(), r.end());
        t.push_back({i, k, j});
        out.push_back(std::move(t));
      }
    }
  }
  return out;
}

Triangles all_triangles(int n) {
  Triangles out;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) out.push_back({i, j, k});
    }
  }
  return out;
}

std::vector<int> indices_of(const Triangles& candidates, const Triangles& triangulation) {
  std::vector<int> out;
  for (const auto& t : triangulation) {
    const auto it = std::lower_bound(candidates.begin(), candidates.end(), t);
    assert(it != candidates.end() && *it == t);
    out.push_back(static_cast<int>(it - candidates.begin()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

RingTable build_table(int n) {
  RingTable table{all_triangles(n), {}};
  for (const auto& t : triangulations_of(0, n - 1)) table.triangulations.push_back(indices_of(table.triangles, t));
  std::sort(table.triangulations.begin(), table.triangulations.end());
  return table;
}

std::array<RingTable, kMaxTableRing + 1> build_tables() {
  std::array<RingTable, kMaxTableRing + 1> out;
  for (int n = kMinRing; n <= kMaxTableRing; ++n) out[static_cast<std::size_t>(n)] = build_table(n);
  return out;
}

constexpr std::size_t kMaxCandidates = 35;  // C(7, 3)

/// ring_triangle_quality of each candidate of the table, evaluated when first asked for.
class CandidateQualities {
 public:
  CandidateQualities(const RingProblem& p, const RingTable& table) : p_(p), table_(table) {
    assert(table.triangles.size() <= kMaxCandidates);
  }
  std::optional<double> operator()(int candidate) {
    const auto c = static_cast<std::size_t>(candidate);
    if (!known_[c]) {
      const auto& t = table_.triangles[c];
      q_[c] = ring_triangle_quality(p_, t[0], t[1], t[2]);
      known_[c] = true;
    }
    return q_[c];
  }

 private:
  const RingProblem& p_;
  const RingTable& table_;
  std::array<std::optional<double>, kMaxCandidates> q_{};
  std::array<bool, kMaxCandidates> known_{};
};

/// The worst of the triangulation's candidate qualities, when it is valid and beats `beat`;
/// std::nullopt otherwise. Candidates after the one that decides it are not evaluated.
std::optional<double> worst_of(const std::vector<int>& triangulation, CandidateQualities& q,
                               std::optional<double> beat) {
  std::optional<double> worst;
  for (const int t : triangulation) {
    const auto qt = q(t);
    if (!qt) return std::nullopt;
    worst = worst ? std::min(*worst, *qt) : *qt;
    if (beat && !(*worst > *beat)) return std::nullopt;
  }
  return worst;
}

}  // namespace

const RingTable& ring_table(int n) {
  assert(n >= kMinRing && n <= kMaxTableRing);
  static const std::array<RingTable, kMaxTableRing + 1> tables = build_tables();
  return tables[static_cast<std::size_t>(n)];
}

std::optional<RingChoice> best_by_table(const RingProblem& p) {
  const RingTable& table = ring_table(p.size());
  CandidateQualities q(p, table);
  // Strictly better only: among equal worst values the first, lexicographically smallest, stays.
  const std::vector<int>* chosen = nullptr;
  double best = 0.0;
  for (const auto& triangulation : table.triangulations) {
    const auto worst = worst_of(triangulation, q, chosen ? std::optional<double>(best) : std::nullopt);
    if (worst) {
      chosen = &triangulation;
      best = *worst;
    }
  }
  if (!chosen) return std::nullopt;
  RingChoice out{{}, best};
  for (const int t : *chosen) out.triangles.push_back(table.triangles[static_cast<std::size_t>(t)]);
  return out;
}

}  // namespace meshswap::swap
