#include "gen/jittered_grid.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gen/cube_model.hpp"
#include "gen/random_points.hpp"
#include "geometry/predicates.hpp"

namespace meshswap::gen {
namespace {

using Index3 = std::array<std::size_t, 3>;  // a grid point or a small cube, (i, j, l)

// Face codes 4t + i of every tet must fit 32 bits below 0xFFFFFFFF, as for random_cube.
constexpr std::size_t kMaxTets = (std::size_t{0xFFFFFFFFu} - 3) / 4;

constexpr std::size_t max_cubes_per_axis() {
  std::size_t k = 1;
  while (6 * (k + 1) * (k + 1) * (k + 1) <= kMaxTets) ++k;
  return k;
}
constexpr std::size_t kMaxK = max_cubes_per_axis();
static_assert(kMaxK == 563, "jittered_grid.hpp states the limit");
// The most points whose k is at most kMaxK: round(cbrt(n)) <= kMaxK + 1 iff 8n < (2 kMaxK + 3)^3.
constexpr std::size_t kMaxGridPoints = ((2 * kMaxK + 3) * (2 * kMaxK + 3) * (2 * kMaxK + 3) - 1) / 8;

// A displacement that would make a tet non-positive is halved at most this many times.
constexpr int kMaxHalvings = 4;
// Each coordinate of a displacement is at most this fraction of h.
constexpr double kJitter = 0.4;

bool bit(std::uint32_t c, std::size_t axis) { return ((c >> axis) & 1u) != 0; }

// round(cbrt(n)) in integers: the m with (2m - 1)^3 <= 8n < (2m + 1)^3 (never a tie: (2m + 1)^3
// is odd). For n <= kMaxGridPoints: at most kMaxK + 2 steps, no overflow.
std::size_t rounded_cube_root(std::size_t n) {
  std::size_t m = 0;
  while ((2 * m + 1) * (2 * m + 1) * (2 * m + 1) <= 8 * n) ++m;
  return m;
}

// k = max(1, round(cbrt(points)) - 1).
std::size_t cubes_per_axis(std::size_t points) {
  const std::size_t m = rounded_cube_root(points);
  return m >= 2 ? m - 1 : 1;
}

// The grid of k x k x k small cubes. Grid point p is vertex p[0] + (k+1) (p[1] + (k+1) p[2]);
// small cube q (its corner 0 at grid point q) is cube q[0] + k (q[1] + k q[2]); corner c of
// small cube q is grid point q + (bit 0 of c, bit 1 of c, bit 2 of c), as in cube_model.hpp.
struct Grid {
  std::size_t k;

  std::uint32_t vertex(const Index3& p) const {
    return static_cast<std::uint32_t>(p[0] + (k + 1) * (p[1] + (k + 1) * p[2]));
  }
  std::size_t cube(const Index3& q) const { return q[0] + k * (q[1] + k * q[2]); }
  std::uint32_t corner(const Index3& q, std::uint32_t c) const {
    return vertex({q[0] + bit(c, 0), q[1] + bit(c, 1), q[2] + bit(c, 2)});
  }
  // (2i - k) / k: both integers exact, one rounding, exactly -1 and +1 at the ends.
  double coordinate(std::size_t i) const {
    return (2.0 * static_cast<double>(i) - static_cast<double>(k)) / static_cast<double>(k);
  }
  double h() const { return 2.0 / static_cast<double>(k); }
  bool on_boundary(std::size_t i) const { return i == 0 || i == k; }
};

// Calls f(p) for every p in [lo, hi)^3 in vertex order: x fastest, then y, then z.
template <class F>
void for_each_index(std::size_t lo, std::size_t hi, F&& f) {
  for (std::size_t l = lo; l < hi; ++l) {
    for (std::size_t j = lo; j < hi; ++j) {
      for (std::size_t i = lo; i < hi; ++i) f(Index3{i, j, l});
    }
  }
}

std::vector<double> grid_xyz(const Grid& g) {
  std::vector<double> xyz;
  xyz.reserve(3 * (g.k + 1) * (g.k + 1) * (g.k + 1));
  for_each_index(0, g.k + 1, [&](const Index3& p) {
    for (const std::size_t i : p) xyz.push_back(g.coordinate(i));
  });
  return xyz;
}

// Small cube by small cube, each one's Kuhn tets in cube::kuhn_tets() order.
std::vector<std::uint32_t> grid_tets(const Grid& g, const std::vector<std::uint32_t>& kuhn) {
  std::vector<std::uint32_t> tets;
  tets.reserve(6 * 4 * g.k * g.k * g.k);
  for_each_index(0, g.k, [&](const Index3& q) {
    for (const std::uint32_t c : kuhn) tets.push_back(g.corner(q, c));
  });
  return tets;
}

// For each corner c of a small cube, the Kuhn tets (0..5) that have it: all 6 for corners 0
// and 7, 2 for the others.
using TetsAtCorner = std::array<std::vector<std::size_t>, cube::kCorners>;

TetsAtCorner kuhn_tets_at_corners(const std::vector<std::uint32_t>& kuhn) {
  TetsAtCorner at;
  for (std::size_t t = 0; t < kuhn.size() / 4; ++t) {
    for (std::size_t m = 0; m < 4; ++m) at[kuhn[4 * t + m]].push_back(t);
  }
  return at;
}

// Whether every tet around interior grid point p is strictly positive (exact orient3d). Its
// 24 tets are in the 8 small cubes q = p - (1, 1, 1) + (bits of o), o = 0..7, where p is
// corner 7 - o.
bool positive_around(const Grid& g, const Index3& p, const TetsAtCorner& at,
                     const std::vector<std::uint32_t>& tets, std::span<const double> xyz) {
  for (std::uint32_t o = 0; o < cube::kCorners; ++o) {
    const Index3 q = {p[0] - 1 + bit(o, 0), p[1] - 1 + bit(o, 1), p[2] - 1 + bit(o, 2)};
    for (const std::size_t t : at[7 - o]) {
      const std::uint32_t* v = &tets[4 * (6 * g.cube(q) + t)];
      if (geom::orient3d(&xyz[3 * v[0]], &xyz[3 * v[1]], &xyz[3 * v[2]], &xyz[3 * v[3]]) <= 0) return false;
    }
  }
  return true;
}

// Moves interior grid point p by d, d / 2, ..., d / 2^kMaxHalvings, the first that keeps the
// tets around it positive (halving is exact), or leaves it where it is.
void move_vertex(const Grid& g, const Index3& p, std::array<double, 3> d, const TetsAtCorner& at,
                 const std::vector<std::uint32_t>& tets, std::span<double> xyz) {
  double* x = &xyz[3 * g.vertex(p)];
  const std::array<double, 3> home = {x[0], x[1], x[2]};
  for (int halvings = 0; halvings <= kMaxHalvings; ++halvings) {
    for (std::size_t a = 0; a < 3; ++a) x[a] = home[a] + d[a];
    if (positive_around(g, p, at, tets, xyz)) return;
    for (double& da : d) da *= 0.5;
  }
  std::copy(home.begin(), home.end(), x);
}

// Invariant: every tet is strictly positive before each vertex is processed. It holds at the
// start (each grid coordinate is the exact (2i - k) / k rounded once, off by at most 2^-53, far
// less than h >= 2 / kMaxK), and processing a vertex changes only its own tets and keeps them
// positive, or puts the vertex back. So all tets are positive at the end.
void jitter(const Grid& g, std::uint64_t seed, const std::vector<std::uint32_t>& kuhn,
            const std::vector<std::uint32_t>& tets, std::span<double> xyz) {
  const TetsAtCorner at = kuhn_tets_at_corners(kuhn);
  const double scale = kJitter * g.h();
  std::mt19937_64 engine(seed);
  for_each_index(1, g.k, [&](const Index3& p) {
    std::array<double, 3> d{};
    for (double& da : d) da = coordinate_from_bits(engine()) * scale;
    move_vertex(g, p, d, at, tets, xyz);
  });
}

// The model edge (0-based) along `axis` whose lower corner is `low`.
int edge_along(std::size_t axis, std::uint32_t low) {
  for (int e = 0; e < cube::kEdges; ++e) {
    const auto ends = cube::edge_corners(e);
    if (ends[0] == low && ends[1] == (low | (1u << axis))) return e;
  }
  assert(false && "no such cube edge");
  return -1;
}

// The lowest-dimensional model entity holding grid point p (numbering of cube_model.hpp): the
// coordinates at 0 or k say which corner, edge or face; none, the region.
io::ModelRef vertex_entity(const Grid& g, const Index3& p) {
  std::uint32_t corner = 0;  // bit a set when p[a] == k
  int on = 0;
  std::size_t on_axis = 0, free_axis = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    if (!g.on_boundary(p[a])) {
      free_axis = a;
      continue;
    }
    ++on;
    on_axis = a;
    if (p[a] == g.k) corner |= 1u << a;
  }
  switch (on) {
    case 0: return cube::kRegion;
    case 1: return {2, static_cast<int>(2 * on_axis + bit(corner, on_axis)) + 1};
    case 2: return {1, edge_along(free_axis, corner) + 1};
    default: return {0, static_cast<int>(corner) + 1};
  }
}

std::vector<io::ModelRef> vertex_classes(const Grid& g) {
  std::vector<io::ModelRef> classes;
  classes.reserve((g.k + 1) * (g.k + 1) * (g.k + 1));
  for_each_index(0, g.k + 1, [&](const Index3& p) { classes.push_back(vertex_entity(g, p)); });
  return classes;
}

// The (Kuhn tet, opposite corner) pairs whose face lies on the side x_axis = side of a small
// cube: two per side, the square's two triangles.
std::vector<std::pair<std::size_t, unsigned>> kuhn_faces_on(std::size_t axis, std::uint32_t side,
                                                            const std::vector<std::uint32_t>& kuhn) {
  std::vector<std::pair<std::size_t, unsigned>> faces;
  for (std::size_t t = 0; t < kuhn.size() / 4; ++t) {
    for (unsigned i = 0; i < 4; ++i) {
      const auto& f = cube::kOutwardFace[i];
      const auto on_side = [&](unsigned m) { return bit(kuhn[4 * t + m], axis) == (side == 1); };
      if (std::all_of(f.begin(), f.end(), on_side)) faces.emplace_back(t, i);
    }
  }
  assert(faces.size() == 2);
  return faces;
}

// Model face (2, 2 axis + side + 1) is the cube's side x_axis = side (cube_model.hpp): its
// k^2 squares are the sides of the small cubes with q[axis] = 0 or k - 1. Tets are positive,
// so each face opposite a vertex, oriented by cube::kOutwardFace, faces out of its tet: outwards.
void add_boundary(const Grid& g, const std::vector<std::uint32_t>& kuhn, io::MeshData& out) {
  out.facets.reserve(3 * 12 * g.k * g.k);
  out.facet_class.reserve(12 * g.k * g.k);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const std::size_t b1 = axis == 0 ? 1 : 0, b2 = axis == 2 ? 1 : 2;  // the other two axes
    for (std::uint32_t side = 0; side < 2; ++side) {
      const auto faces = kuhn_faces_on(axis, side, kuhn);
      const io::ModelRef ref{2, static_cast<int>(2 * axis + side) + 1};
      for (std::size_t s2 = 0; s2 < g.k; ++s2) {
        for (std::size_t s1 = 0; s1 < g.k; ++s1) {
          Index3 q{};
          q[axis] = side == 1 ? g.k - 1 : 0;
          q[b1] = s1;
          q[b2] = s2;
          const std::uint32_t* tet0 = &out.cells[4 * 6 * g.cube(q)];
          for (const auto& [t, i] : faces) {
            for (const unsigned m : cube::kOutwardFace[i]) out.facets.push_back(tet0[4 * t + m]);
            out.facet_class.push_back(ref);
          }
        }
      }
    }
  }
}

// The 8 corners as points on model vertices (0, c+1); each model edge e as its k segments
// from its lower corner up, on (1, e+1).
void add_lower(const Grid& g, io::MeshData& out) {
  io::LowerElements lines{1, {}, {}}, points{0, {}, {}};
  for (int e = 0; e < cube::kEdges; ++e) {
    const auto ends = cube::edge_corners(e);
    const auto axis = static_cast<std::size_t>(std::countr_zero(ends[0] ^ ends[1]));  // they differ in one bit
    Index3 p = {g.k * bit(ends[0], 0), g.k * bit(ends[0], 1), g.k * bit(ends[0], 2)};
    for (std::size_t s = 0; s < g.k; ++s) {
      lines.vertices.push_back(g.vertex(p));
      ++p[axis];
      lines.vertices.push_back(g.vertex(p));
      lines.classes.push_back({1, e + 1});
    }
  }
  for (std::uint32_t c = 0; c < cube::kCorners; ++c) {
    points.vertices.push_back(g.vertex({g.k * bit(c, 0), g.k * bit(c, 1), g.k * bit(c, 2)}));
    points.classes.push_back({0, static_cast<int>(c) + 1});
  }
  out.lower = {std::move(points), std::move(lines)};
}

}  // namespace

io::MeshData jittered_grid_cube(std::size_t points, std::uint64_t seed) {
  if (points > kMaxGridPoints) {
    throw std::invalid_argument("jittered_grid_cube: " + std::to_string(points) +
                                " points is more than the " + std::to_string(kMaxGridPoints) +
                                " that 32-bit indices allow");
  }
  const Grid g{cubes_per_axis(points)};
  const std::vector<std::uint32_t> kuhn = cube::kuhn_tets();
  io::MeshData out;
  out.dim = 3;
  std::vector<double> xyz = grid_xyz(g);
  out.cells = grid_tets(g, kuhn);
  jitter(g, seed, kuhn, out.cells, xyz);
  out.xyz.assign(xyz.begin(), xyz.end());
  out.vertex_class = vertex_classes(g);
  out.cell_class.assign(out.cells.size() / 4, cube::kRegion);
  add_boundary(g, kuhn, out);
  add_lower(g, out);
  out.model = cube::model();
  out.physicals = cube::physicals();
  return out;
}

}  // namespace meshswap::gen
