// Multi-face removal's choice (face_removal.hpp) against a brute force written here from
// scratch: every connected set of the tree's faces holding the root, its boundary's new tets
// (w, u, p, q) made and judged directly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "geometry/predicates.hpp"
#include "quality/angles.hpp"
#include "swap3d/face_removal.hpp"

namespace meshswap::testing {
namespace {

using swap::FaceRemovalProblem;
using swap::Point;
using swap::SandwichTriangle;
using swap::TetQuality;
using Triangle = std::array<int, 3>;

int orient(const Point& a, const Point& b, const Point& c, const Point& d) {
  return geom::orient3d(a.data(), b.data(), c.data(), d.data());
}

double min_sine(const Point& a, const Point& b, const Point& c, const Point& d) {
  return quality::tet_min_sine(a.data(), b.data(), c.data(), d.data());
}
/// Few distinct values: many ties.
double coarse(const Point& a, const Point& b, const Point& c, const Point& d) {
  return std::floor(min_sine(a, b, c, d) * 6.0) / 6.0;
}

/// u above, w below, and a polygon p_0 .. p_{k-1} between them at increasing angles (counter-
/// clockwise seen from u), random radii and heights: some new tets come out negative.
struct Config {
  Point u, w;
  std::vector<Point> p;
  std::vector<Triangle> faces;  // a triangulation of the polygon, each counter-clockwise seen from u
};

/// Splits the polygon a .. b (indices, a < b, closed by the edge (a, b)) at a random apex.
void random_triangulation(std::mt19937_64& rng, int a, int b, std::vector<Triangle>& out) {
  if (b - a < 2) return;
  const int k = std::uniform_int_distribution<int>(a + 1, b - 1)(rng);
  out.push_back({a, k, b});
  random_triangulation(rng, a, k, out);
  random_triangulation(rng, k, b, out);
}

Config random_config(std::mt19937_64& rng, int k) {
  std::uniform_real_distribution<double> apex(0.4, 1.4), angle(0.0, 2 * std::numbers::pi), radius(0.3, 1.5),
      height(-0.5, 0.5), shift(-0.3, 0.3);
  for (;;) {
    Config c{{shift(rng), shift(rng), apex(rng)}, {shift(rng), shift(rng), -apex(rng)}, {}, {}};
    std::vector<double> angles(static_cast<std::size_t>(k));
    for (auto& a : angles) a = angle(rng);
    std::sort(angles.begin(), angles.end());
    for (const double a : angles) {
      const double r = radius(rng);
      c.p.push_back({r * std::cos(a), r * std::sin(a), height(rng)});
    }
    random_triangulation(rng, 0, k - 1, c.faces);
    // The old tets (t, u) and (t, w) must be a mesh: each positive.
    bool positive = true;
    for (const auto& t : c.faces) {
      const Point &a = c.p[static_cast<std::size_t>(t[0])], &b = c.p[static_cast<std::size_t>(t[1])],
                  &d = c.p[static_cast<std::size_t>(t[2])];
      positive = positive && orient(a, b, d, c.u) > 0 && orient(b, a, d, c.w) > 0;
    }
    if (positive) return c;
  }
}

bool shares_edge(const Triangle& a, const Triangle& b, int& ka) {
  for (int k = 0; k < 3; ++k) {
    const int x = a[static_cast<std::size_t>(k)], y = a[static_cast<std::size_t>((k + 1) % 3)];
    for (int j = 0; j < 3; ++j) {
      if (b[static_cast<std::size_t>(j)] == y && b[static_cast<std::size_t>((j + 1) % 3)] == x) {
        ka = k;
        return true;
      }
    }
  }
  return false;
}

/// The tree over the faces, breadth first from `root`; each link across an edge is cut
/// (left kNone, that side of the tree dropped) with probability `cut`. parent[i]: the
/// tree index of face i's parent (-1 at the root).
struct Tree {
  std::vector<SandwichTriangle> nodes;
  std::vector<int> parent;
};

Tree tree_of(std::mt19937_64& rng, const Config& c, std::size_t root, double cut) {
  std::bernoulli_distribution cut_here(cut);
  Tree t;
  std::vector<int> index(c.faces.size(), -1);
  std::vector<std::size_t> order{root};
  index[root] = 0;
  t.nodes.push_back({c.faces[root], {SandwichTriangle::kNone, SandwichTriangle::kNone, SandwichTriangle::kNone}});
  t.parent.push_back(-1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t f = 0; f < c.faces.size(); ++f) {
      int k = 0;
      if (index[f] >= 0 || !shares_edge(c.faces[order[i]], c.faces[f], k) || cut_here(rng)) continue;
      index[f] = static_cast<int>(t.nodes.size());
      int back = 0;
      shares_edge(c.faces[f], c.faces[order[i]], back);
      SandwichTriangle child{c.faces[f], {SandwichTriangle::kNone, SandwichTriangle::kNone, SandwichTriangle::kNone}};
      child.next[static_cast<std::size_t>(back)] = SandwichTriangle::kParent;
      t.nodes[i].next[static_cast<std::size_t>(k)] = index[f];
      t.nodes.push_back(child);
      t.parent.push_back(static_cast<int>(i));
      order.push_back(f);
    }
  }
  return t;
}

/// Brute force: the best worst new quality over every connected set holding the root.
std::optional<double> brute_force_best(const Config& c, const Tree& t, const TetQuality& q) {
  const std::size_t m = t.nodes.size();
  std::optional<double> best;
  for (std::uint32_t set = 1; set < (std::uint32_t{1} << m); set += 2) {  // the root always in
    bool connected = true;
    for (std::size_t i = 1; i < m; ++i) {
      if ((set >> i & 1) && !(set >> t.parent[i] & 1)) connected = false;
    }
    if (!connected) continue;
    double worst = std::numeric_limits<double>::infinity();
    bool valid = true;
    for (std::size_t i = 0; i < m && valid; ++i) {
      if (!(set >> i & 1)) continue;
      for (std::size_t k = 0; k < 3; ++k) {
        const int j = t.nodes[i].next[k];
        if (j == SandwichTriangle::kParent || (j >= 0 && (set >> j & 1))) continue;  // inside the set
        const Point& a = c.p[static_cast<std::size_t>(t.nodes[i].v[k])];
        const Point& b = c.p[static_cast<std::size_t>(t.nodes[i].v[(k + 1) % 3])];
        if (orient(c.w, c.u, a, b) <= 0) {
          valid = false;
          break;
        }
        worst = std::min(worst, q(c.w, c.u, a, b));
      }
    }
    if (valid && (!best || worst > *best)) best = worst;
  }
  return best;
}

std::optional<swap::FaceRemovalChoice> solve(const Config& c, const Tree& t, const TetQuality& q,
                                             std::optional<double> must_beat = std::nullopt) {
  return swap::best_face_removal(FaceRemovalProblem{c.u, c.w, c.p, t.nodes, q, must_beat});
}

/// The choice's own new tets, made here from its edges: positive, their worst its worst, and
/// they close around the edge (w, u): |G| + 2 edges, each vertex starting one.
void expect_sound(const Config& c, const swap::FaceRemovalChoice& r, const TetQuality& q) {
  ASSERT_EQ(r.edges.size(), r.faces.size() + 2);
  EXPECT_EQ(r.faces.front(), 0);
  double worst = std::numeric_limits<double>::infinity();
  std::vector<int> starts, ends;
  for (const auto& e : r.edges) {
    const Point& a = c.p[static_cast<std::size_t>(e[0])];
    const Point& b = c.p[static_cast<std::size_t>(e[1])];
    EXPECT_GT(orient(c.w, c.u, a, b), 0);
    worst = std::min(worst, q(c.w, c.u, a, b));
    starts.push_back(e[0]);
    ends.push_back(e[1]);
  }
  std::sort(starts.begin(), starts.end());
  std::sort(ends.begin(), ends.end());
  EXPECT_EQ(starts, ends);
  EXPECT_EQ(std::adjacent_find(starts.begin(), starts.end()), starts.end());
  EXPECT_EQ(worst, r.worst);
}

TEST(FaceRemoval, AgreesWithBruteForceOnRandomSandwiches) {
  std::mt19937_64 rng(2002);
  int found = 0, none = 0, multi = 0;
  for (int k = 3; k <= 12; ++k) {
    for (int trial = 0; trial < 60; ++trial) {
      const Config c = random_config(rng, k);
      const std::size_t root = std::uniform_int_distribution<std::size_t>(0, c.faces.size() - 1)(rng);
      const Tree t = tree_of(rng, c, root, trial % 3 == 0 ? 0.3 : 0.0);
      for (const TetQuality& q : {TetQuality(min_sine), TetQuality(coarse)}) {
        SCOPED_TRACE(::testing::Message() << "k = " << k << ", trial " << trial);
        const auto dp = solve(c, t, q);
        const auto brute = brute_force_best(c, t, q);
        ASSERT_EQ(dp.has_value(), brute.has_value());
        if (!dp) {
          ++none;
          continue;
        }
        ++found;
        multi += dp->faces.size() > 1;
        EXPECT_EQ(dp->worst, *brute);
        expect_sound(c, *dp, q);
      }
    }
  }
  EXPECT_GT(found, 300);
  EXPECT_GT(none, 20);
  EXPECT_GT(multi, 100);
}

TEST(FaceRemoval, MustBeatGivesTheSameChoiceOrNone) {
  std::mt19937_64 rng(7);
  int kept = 0, refused = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Config c = random_config(rng, 4 + trial % 8);
    const Tree t = tree_of(rng, c, 0, 0.0);
    const auto free = solve(c, t, min_sine);
    if (!free) continue;
    const auto below = solve(c, t, min_sine, free->worst - 1e-3);
    ASSERT_TRUE(below);
    EXPECT_EQ(below->faces, free->faces);
    EXPECT_EQ(below->edges, free->edges);
    ++kept;
    EXPECT_FALSE(solve(c, t, min_sine, free->worst));
    ++refused;
  }
  EXPECT_GT(kept, 100);
  EXPECT_GT(refused, 100);
}

TEST(FaceRemoval, EachTreeEdgeIsJudgedAtMostOnceAndOnlyPositiveTets) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Config c = random_config(rng, 3 + trial % 10);
    const Tree t = tree_of(rng, c, 0, 0.2);
    int calls = 0;
    const TetQuality counted = [&](const Point& a, const Point& b, const Point& d, const Point& e) {
      ++calls;
      EXPECT_GT(orient(a, b, d, e), 0);
      return min_sine(a, b, d, e);
    };
    solve(c, t, counted);
    const int edges = static_cast<int>(3 * t.nodes.size() - (t.nodes.size() - 1));  // all but the parents'
    EXPECT_LE(calls, edges);
  }
}

TEST(FaceRemoval, ASingleFaceIsTheTwoThreeFlip) {
  // A flat triangle between two apexes over its middle: the three new tets around (w, u).
  const Config c{{0.1, 0.1, 1}, {0.1, 0.1, -1}, {{1, 0, 0}, {0, 1, 0}, {-1, -1, 0}}, {{0, 1, 2}}};
  std::mt19937_64 rng(1);
  const Tree t = tree_of(rng, c, 0, 0.0);
  const auto r = solve(c, t, min_sine);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->faces, std::vector<int>{0});
  EXPECT_EQ(r->edges.size(), 3u);
  expect_sound(c, *r, min_sine);
}

}  // namespace
}  // namespace meshswap::testing
