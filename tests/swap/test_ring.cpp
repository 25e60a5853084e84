// The edge swap's choice of ring triangulation: table and dynamic programming against each
// other and against a brute force written here from scratch (non-crossing diagonal sets).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "geometry/predicates.hpp"
#include "quality/angles.hpp"
#include "swap3d/edge_ring.hpp"
#include "swap3d/ring_tables.hpp"

namespace meshswap::testing {
namespace {

using swap::Point;
using swap::RingChoice;
using swap::RingMethod;
using swap::TetQuality;
using Triangle = std::array<int, 3>;
using Triangulation = std::vector<Triangle>;  // sorted, each triangle ascending

int orient(const Point& a, const Point& b, const Point& c, const Point& d) {
  return geom::orient3d(a.data(), b.data(), c.data(), d.data());
}

double volume(const Point& a, const Point& b, const Point& c, const Point& d) {
  const auto e = [&](const Point& p, int i) { return p[i] - a[i]; };
  return (e(b, 0) * (e(c, 1) * e(d, 2) - e(c, 2) * e(d, 1)) - e(b, 1) * (e(c, 0) * e(d, 2) - e(c, 2) * e(d, 0)) +
          e(b, 2) * (e(c, 0) * e(d, 1) - e(c, 1) * e(d, 0))) /
         6.0;
}

std::size_t choose3(int n) { return static_cast<std::size_t>(n * (n - 1) * (n - 2) / 6); }

// ---- the edge and its ring ---------------------------------------------------------------

struct Ring {
  Point s, n;
  std::vector<Point> r;
  const Point& at(int i) const { return r[static_cast<std::size_t>(i)]; }
  int size() const { return static_cast<int>(r.size()); }
};

/// The test's own statement of the convention: above (apex n) and below (apex s).
std::array<std::array<Point, 4>, 2> tets_of(const Ring& g, const Triangle& t) {
  const Point &a = g.at(t[0]), &b = g.at(t[1]), &c = g.at(t[2]);
  return {{{a, b, c, g.n}, {a, c, b, g.s}}};
}

bool old_tets_positive(const Ring& g) {
  for (int i = 0; i < g.size(); ++i) {
    if (orient(g.s, g.n, g.at(i), g.at((i + 1) % g.size())) <= 0) return false;
  }
  return true;
}

/// s and n near (0, 0, -1) and (0, 0, 1); the ring at increasing random angles, random radii
/// and heights, so that many rings are not convex seen from n and some tets come out negative.
Ring random_ring(std::mt19937_64& rng, int size) {
  std::uniform_real_distribution<double> apex(0.6, 1.4), angle(0.0, 2 * std::numbers::pi), radius(0.2, 1.5),
      height(-0.7, 0.7);
  for (;;) {
    Ring g{{0, 0, -apex(rng)}, {0, 0, apex(rng)}, {}};
    std::vector<double> angles(static_cast<std::size_t>(size));
    for (auto& a : angles) a = angle(rng);
    std::sort(angles.begin(), angles.end());
    for (const double a : angles) {
      const double rr = radius(rng);
      g.r.push_back({rr * std::cos(a), rr * std::sin(a), height(rng)});
    }
    if (old_tets_positive(g)) return g;
  }
}

/// Convex and flat: every candidate tet is positive.
Ring regular_ring(int size) {
  Ring g{{0, 0, -1}, {0, 0, 1}, {}};
  for (int i = 0; i < size; ++i) {
    const double a = 2 * std::numbers::pi * i / size;
    g.r.push_back({std::cos(a), std::sin(a), 0.0});
  }
  return g;
}

// ---- qualities -----------------------------------------------------------------------------

double min_sine(const Point& a, const Point& b, const Point& c, const Point& d) {
  return quality::tet_min_sine(a.data(), b.data(), c.data(), d.data());
}

/// Few distinct values: many ties, so the tie rule decides often.
double coarse(const Point& a, const Point& b, const Point& c, const Point& d) {
  return std::floor(min_sine(a, b, c, d) * 6.0) / 6.0;
}

double constant(const Point&, const Point&, const Point&, const Point&) { return 1.0; }

/// Counts its calls and fails the test if one is on a tet that is not positive.
struct CountingQuality {
  TetQuality inner;
  int calls = 0;
  TetQuality function() {
    return [this](const Point& a, const Point& b, const Point& c, const Point& d) {
      ++calls;
      EXPECT_GT(orient(a, b, c, d), 0);
      return inner(a, b, c, d);
    };
  }
};

// ---- brute force ---------------------------------------------------------------------------

bool cross(const std::array<int, 2>& d, const std::array<int, 2>& e) {
  return (d[0] < e[0] && e[0] < d[1] && d[1] < e[1]) || (e[0] < d[0] && d[0] < e[1] && e[1] < d[1]);
}

/// The triangles of a maximal set of non-crossing diagonals: the 3-cycles of its edges.
Triangulation triangles_of(int n, const std::vector<std::array<int, 2>>& diagonals) {
  std::set<std::array<int, 2>> edges(diagonals.begin(), diagonals.end());
  for (int i = 0; i + 1 < n; ++i) edges.insert({i, i + 1});
  edges.insert({0, n - 1});
  Triangulation out;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k)
        if (edges.count({i, j}) && edges.count({j, k}) && edges.count({i, k})) out.push_back({i, j, k});
  return out;
}

void extend(int n, const std::vector<std::array<int, 2>>& all, std::size_t next, std::vector<std::array<int, 2>>& chosen,
            std::vector<Triangulation>& out) {
  if (chosen.size() == static_cast<std::size_t>(n - 3)) {
    out.push_back(triangles_of(n, chosen));
    return;
  }
  for (std::size_t d = next; d < all.size(); ++d) {
    if (std::any_of(chosen.begin(), chosen.end(), [&](const auto& c) { return cross(c, all[d]); })) continue;
    chosen.push_back(all[d]);
    extend(n, all, d + 1, chosen, out);
    chosen.pop_back();
  }
}

/// Every triangulation of the convex n-gon, each sorted, the list sorted. Cached per n.
const std::vector<Triangulation>& all_triangulations(int n) {
  static std::map<int, std::vector<Triangulation>> cache;
  auto& out = cache[n];
  if (!out.empty()) return out;
  std::vector<std::array<int, 2>> diagonals, chosen;
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j)
      if (!(i == 0 && j == n - 1)) diagonals.push_back({i, j});
  extend(n, diagonals, 0, chosen, out);
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<double> worst_of(const Ring& g, const Triangulation& t, const TetQuality& q) {
  double worst = std::numeric_limits<double>::infinity();
  for (const auto& tri : t) {
    for (const auto& k : tets_of(g, tri)) {
      if (orient(k[0], k[1], k[2], k[3]) <= 0) return std::nullopt;
      worst = std::min(worst, q(k[0], k[1], k[2], k[3]));
    }
  }
  return worst;
}

/// Largest worst; among equals, the first in the sorted list (lexicographically smallest).
std::optional<RingChoice> brute_force(const Ring& g, const TetQuality& q) {
  std::optional<RingChoice> best;
  for (const auto& t : all_triangulations(g.size())) {
    const auto w = worst_of(g, t, q);
    if (w && (!best || *w > best->worst)) best = RingChoice{t, *w};
  }
  return best;
}

// ---- checks on one answer ------------------------------------------------------------------

std::optional<RingChoice> solve(const Ring& g, const TetQuality& q, RingMethod m) {
  return swap::best_ring_triangulation(g.s, g.n, g.r, q, m);
}

void expect_same(const std::optional<RingChoice>& a, const std::optional<RingChoice>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_EQ(a->triangles, b->triangles);
  EXPECT_EQ(a->worst, b->worst);
}

/// Valid, fills the old tets' volume, and `worst` is what the tets say.
void expect_sound(const Ring& g, const RingChoice& c, const TetQuality& q) {
  ASSERT_EQ(c.triangles.size(), static_cast<std::size_t>(g.size() - 2));
  EXPECT_TRUE(std::is_sorted(c.triangles.begin(), c.triangles.end()));
  double old_volume = 0, new_volume = 0, worst = std::numeric_limits<double>::infinity();
  for (int i = 0; i < g.size(); ++i) old_volume += volume(g.s, g.n, g.at(i), g.at((i + 1) % g.size()));
  for (const auto& t : c.triangles) {
    EXPECT_TRUE(t[0] < t[1] && t[1] < t[2]);
    for (const auto& k : tets_of(g, t)) {
      EXPECT_GT(orient(k[0], k[1], k[2], k[3]), 0);
      new_volume += std::abs(volume(k[0], k[1], k[2], k[3]));
      worst = std::min(worst, q(k[0], k[1], k[2], k[3]));
    }
  }
  EXPECT_NEAR(new_volume, old_volume, 1e-12 * old_volume);
  EXPECT_EQ(c.worst, worst);
}

/// Candidate ring triangles whose two tets are both positive.
int valid_candidates(const Ring& g) {
  int count = 0;
  for (int i = 0; i < g.size(); ++i)
    for (int j = i + 1; j < g.size(); ++j)
      for (int k = j + 1; k < g.size(); ++k) {
        const auto tets = tets_of(g, {i, j, k});
        count += orient(tets[0][0], tets[0][1], tets[0][2], tets[0][3]) > 0 &&
                 orient(tets[1][0], tets[1][1], tets[1][2], tets[1][3]) > 0;
      }
  return count;
}

const std::vector<std::pair<const char*, TetQuality>>& qualities() {
  static const std::vector<std::pair<const char*, TetQuality>> q = {
      {"min sine", min_sine}, {"coarse", coarse}, {"constant", constant}};
  return q;
}

// ---- tests ---------------------------------------------------------------------------------

TEST(RingTables, CountsAndContentsMatchTheBruteForce) {
  const std::size_t catalan[] = {1, 2, 5, 14, 42};
  for (int n = 3; n <= 7; ++n) {
    const auto& table = swap::ring_table(n);
    ASSERT_EQ(table.triangles.size(), choose3(n));
    EXPECT_TRUE(std::is_sorted(table.triangles.begin(), table.triangles.end()));
    ASSERT_EQ(table.triangulations.size(), catalan[n - 3]);
    std::vector<Triangulation> listed;
    for (const auto& t : table.triangulations) {
      Triangulation tris;
      for (const int i : t) tris.push_back(table.triangles[static_cast<std::size_t>(i)]);
      listed.push_back(tris);
    }
    EXPECT_EQ(listed, all_triangulations(n)) << "N = " << n;
  }
}

/// The image of a triangulation under the ring symmetry v -> (sign * v + shift) mod n.
Triangulation transformed(const Triangulation& t, int n, int sign, int shift) {
  Triangulation out;
  for (auto tri : t) {
    for (int& v : tri) v = ((sign * v + shift) % n + n) % n;
    std::sort(tri.begin(), tri.end());
    out.push_back(tri);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RingTables, CanonicalShapesUpToRotationAndReflection) {
  const std::size_t shapes[] = {1, 1, 1, 3, 4};
  for (int n = 3; n <= 7; ++n) {
    std::set<Triangulation> canonical;
    for (const auto& t : all_triangulations(n)) {
      Triangulation least = t;
      for (int sign : {1, -1})
        for (int shift = 0; shift < n; ++shift) least = std::min(least, transformed(t, n, sign, shift));
      canonical.insert(least);
    }
    EXPECT_EQ(canonical.size(), shapes[n - 3]) << "N = " << n;
  }
}

TEST(RingConvention, NewTetsOfAConvexRingArePositive) {
  for (int n = 3; n <= 33; ++n) {
    const Ring g = regular_ring(n);
    ASSERT_TRUE(old_tets_positive(g));
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        for (int k = j + 1; k < n; ++k) {
          const auto mine = tets_of(g, {i, j, k});
          const auto theirs = swap::new_tets(g.s, g.n, g.at(i), g.at(j), g.at(k));
          EXPECT_EQ(mine, theirs);
          for (const auto& t : mine) EXPECT_GT(orient(t[0], t[1], t[2], t[3]), 0);
        }
  }
}

TEST(RingChoice, TieRuleOnASymmetricRing) {
  // All triangulations tie: the lexicographically smallest is the fan from r_0.
  const Ring g = regular_ring(6);
  const Triangulation fan = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}};
  for (const auto m : {RingMethod::table, RingMethod::dynamic_programming}) {
    const auto c = solve(g, constant, m);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->triangles, fan);
    EXPECT_EQ(c->worst, 1.0);
  }
}

TEST(RingChoice, TableAndDpAgreeWithBruteForceUpTo7) {
  std::mt19937_64 rng(20070101);
  int found = 0, none = 0;
  for (int n = 3; n <= 7; ++n) {
    for (int trial = 0; trial < 1500; ++trial) {
      const Ring g = random_ring(rng, n);
      for (const auto& [name, q] : qualities()) {
        SCOPED_TRACE(::testing::Message() << "N = " << n << ", trial " << trial << ", " << name);
        const auto expected = brute_force(g, q);
        const auto table = solve(g, q, RingMethod::table);
        const auto dp = solve(g, q, RingMethod::dynamic_programming);
        expect_same(table, expected);
        expect_same(dp, expected);
        if (table) expect_sound(g, *table, q);
        (table ? found : none) += 1;
      }
    }
  }
  // Both outcomes are well represented, or the agreement says little.
  EXPECT_GT(none, found / 10);
  EXPECT_GT(found, none / 10);
}

TEST(RingChoice, DpAgreesWithBruteForceUpTo10) {
  std::mt19937_64 rng(16);
  for (int n = 8; n <= 10; ++n) {
    for (int trial = 0; trial < 150; ++trial) {
      const Ring g = random_ring(rng, n);
      for (const auto& [name, q] : qualities()) {
        SCOPED_TRACE(::testing::Message() << "N = " << n << ", trial " << trial << ", " << name);
        const auto dp = solve(g, q, RingMethod::dynamic_programming);
        expect_same(dp, brute_force(g, q));
        if (dp) expect_sound(g, *dp, q);
      }
    }
  }
}

/// A random triangulation of the sub-polygon r_i .. r_j.
void random_triangulation(std::mt19937_64& rng, int i, int j, Triangulation& out) {
  if (j - i < 2) return;
  const int k = std::uniform_int_distribution<int>(i + 1, j - 1)(rng);
  out.push_back({i, k, j});
  random_triangulation(rng, i, k, out);
  random_triangulation(rng, k, j, out);
}

TEST(RingChoice, DpOnLargeRingsIsSoundAndBeatsRandomTriangulations) {
  std::mt19937_64 rng(1611);
  int found = 0;
  for (int n = 11; n <= 33; ++n) {
    for (int trial = 0; trial < 60; ++trial) {
      // Milder heights than random_ring's: large rings stay valid often enough.
      Ring g = random_ring(rng, n);
      for (auto& p : g.r) p[2] *= 0.3;
      for (const auto& [name, q] : qualities()) {
        SCOPED_TRACE(::testing::Message() << "N = " << n << ", trial " << trial << ", " << name);
        const auto dp = solve(g, q, RingMethod::dynamic_programming);
        if (!dp) continue;
        ++found;
        expect_sound(g, *dp, q);
        for (int r = 0; r < 200; ++r) {
          Triangulation t;
          random_triangulation(rng, 0, n - 1, t);
          std::sort(t.begin(), t.end());
          const auto w = worst_of(g, t, q);
          if (!w) continue;
          EXPECT_TRUE(*w < dp->worst || (*w == dp->worst && t >= dp->triangles));
        }
      }
    }
  }
  EXPECT_GT(found, 100);
}

TEST(RingChoice, InvalidRingsGiveNullopt) {
  // Every ring vertex above n: each upper tet (r_i, r_j, r_k, n) is negative.
  for (int n = 3; n <= 33; ++n) {
    Ring g = regular_ring(n);
    for (auto& p : g.r) p[2] = 2.0;
    ASSERT_TRUE(old_tets_positive(g));
    CountingQuality counted{min_sine};
    EXPECT_FALSE(solve(g, counted.function(), RingMethod::dynamic_programming));
    if (n <= 7) {
      EXPECT_FALSE(solve(g, counted.function(), RingMethod::table));
    }
    EXPECT_EQ(counted.calls, 0);
  }
}

TEST(RingChoice, EachCandidateTetIsEvaluatedOnce) {
  for (int n = 3; n <= 33; ++n) {
    const Ring g = regular_ring(n);
    const int all = static_cast<int>(2 * choose3(n));
    if (n <= 7) {
      CountingQuality table{min_sine};
      ASSERT_TRUE(solve(g, table.function(), RingMethod::table));
      EXPECT_LE(table.calls, all) << "N = " << n;
    }
    CountingQuality dp{min_sine};
    ASSERT_TRUE(solve(g, dp.function(), RingMethod::dynamic_programming));
    EXPECT_LE(dp.calls, all) << "N = " << n;
  }
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const Ring g = random_ring(rng, 3 + trial % 5);
    CountingQuality table{min_sine}, dp{min_sine};
    solve(g, table.function(), RingMethod::table);
    solve(g, dp.function(), RingMethod::dynamic_programming);
    EXPECT_LE(table.calls, 2 * valid_candidates(g));
    EXPECT_LE(dp.calls, 2 * valid_candidates(g));
  }
}

TEST(RingChoice, MustBeatGivesTheSameChoiceOrNone) {
  // With a bound, the answer is the unbounded one when its worst is above the bound, and
  // none otherwise; the bounds tried lie below, at and above each ring's optimum.
  std::mt19937_64 rng(35);
  int kept = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 3 + trial % 8;
    const Ring g = random_ring(rng, n);
    const auto methods = n <= 7 ? std::vector<RingMethod>{RingMethod::table, RingMethod::dynamic_programming}
                                : std::vector<RingMethod>{RingMethod::dynamic_programming};
    for (const auto m : methods) {
      const auto unbounded = solve(g, min_sine, m);
      if (!unbounded) continue;
      for (const double bound : {unbounded->worst - 0.1, unbounded->worst - 1e-9, unbounded->worst, unbounded->worst + 0.05}) {
        SCOPED_TRACE(::testing::Message() << "N = " << n << ", trial " << trial << ", bound " << bound);
        const auto bounded = swap::best_ring_triangulation(g.s, g.n, g.r, min_sine, m, bound);
        if (unbounded->worst > bound) {
          expect_same(bounded, unbounded);
          ++kept;
        } else {
          EXPECT_FALSE(bounded);
          ++refused;
        }
      }
    }
  }
  EXPECT_GT(kept, 1000);
  EXPECT_GT(refused, 1000);
}

TEST(RingChoice, ArgumentsOutsideTheMethodsRangeThrow) {
  const TetQuality q = min_sine;
  EXPECT_THROW(solve(regular_ring(8), q, RingMethod::table), std::invalid_argument);
  EXPECT_THROW(solve(regular_ring(34), q, RingMethod::dynamic_programming), std::invalid_argument);
  const Ring two{{0, 0, -1}, {0, 0, 1}, {{1, 0, 0}, {-1, 0, 0}}};
  EXPECT_THROW(solve(two, q, RingMethod::table), std::invalid_argument);
  EXPECT_THROW(solve(two, q, RingMethod::dynamic_programming), std::invalid_argument);
  EXPECT_THROW(solve(regular_ring(5), TetQuality{}, RingMethod::table), std::invalid_argument);
}

}  // namespace
}  // namespace meshswap::testing
