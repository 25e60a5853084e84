#include "quality/angles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meshswap::quality {
namespace {

struct Vec {
  double x, y, z;
};

Vec from_to(const double* p, const double* q) { return {q[0] - p[0], q[1] - p[1], q[2] - p[2]}; }
Vec cross(Vec a, Vec b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(Vec a) { return std::sqrt(dot(a, a)); }

// The angle at p between rays p->q and p->r.
ScaledSinCos corner(const double* p, const double* q, const double* r) {
  const Vec u = from_to(p, q), v = from_to(p, r);
  return {norm(cross(u, v)), dot(u, v)};
}

// The dihedral at edge p->q between the half-planes through r and through t.
//
//           r          With e = q - p, u = r - p, v = t - p: e × u and e × v are u and v
//          /           less their parts along e, turned a quarter turn about e, so the
//   p ----+----> q     angle between them is the dihedral. |(e × u) × (e × v)| is
//          \           |e| |det(e, u, v)|, and det(e, u, v) = ±six_volume for every edge.
//           t
ScaledSinCos dihedral(const double* p, const double* q, const double* r, const double* t,
                      double six_volume) {
  const Vec e = from_to(p, q);
  return {norm(e) * std::abs(six_volume), dot(cross(e, from_to(p, r)), cross(e, from_to(p, t)))};
}

template <std::size_t N>
AngleExtremes extremes(const std::array<ScaledSinCos, N>& angles) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  AngleExtremes x{inf, -inf, inf};
  for (const ScaledSinCos& a : angles) {
    const double rad = a.radians();
    x.min_angle = std::min(x.min_angle, rad);
    x.max_angle = std::max(x.max_angle, rad);
    x.min_sine = std::min(x.min_sine, a.sine());
  }
  return x;
}

}  // namespace

std::array<ScaledSinCos, 3> triangle_sincos(const double* a, const double* b, const double* c) {
  return {corner(a, b, c), corner(b, c, a), corner(c, a, b)};
}

std::array<ScaledSinCos, 6> tet_dihedral_sincos(const double* a, const double* b,
                                                const double* c, const double* d) {
  const double six_volume = dot(from_to(a, b), cross(from_to(a, c), from_to(a, d)));
  return {dihedral(a, b, c, d, six_volume), dihedral(a, c, b, d, six_volume),
          dihedral(a, d, b, c, six_volume), dihedral(b, c, a, d, six_volume),
          dihedral(b, d, a, c, six_volume), dihedral(c, d, a, b, six_volume)};
}

std::array<double, 3> triangle_angles(const double* a, const double* b, const double* c) {
  const auto sc = triangle_sincos(a, b, c);
  return {sc[0].radians(), sc[1].radians(), sc[2].radians()};
}

std::array<double, 6> tet_dihedral_angles(const double* a, const double* b, const double* c,
                                          const double* d) {
  const auto sc = tet_dihedral_sincos(a, b, c, d);
  std::array<double, 6> rad{};
  std::transform(sc.begin(), sc.end(), rad.begin(), [](ScaledSinCos x) { return x.radians(); });
  return rad;
}

AngleExtremes triangle_extremes(const double* a, const double* b, const double* c) {
  return extremes(triangle_sincos(a, b, c));
}

AngleExtremes tet_extremes(const double* a, const double* b, const double* c, const double* d) {
  return extremes(tet_dihedral_sincos(a, b, c, d));
}

double triangle_min_sine(const double* a, const double* b, const double* c) {
  return triangle_extremes(a, b, c).min_sine;
}

double triangle_max_angle(const double* a, const double* b, const double* c) {
  return triangle_extremes(a, b, c).max_angle;
}

// tet_extremes(...).min_sine up to rounding, from areas: the sine of the dihedral at edge e
// between faces i and j is |e| |6V| / (|n_i| |n_j|), n a face's cross product (twice its
// area vector), since |(e x u) x (e x v)| = |e| |det(e, u, v)|. So
//
//   min sine = |6V| sqrt(min over edges of |e|^2 / (|n_i|^2 |n_j|^2)),
//
// four cross products, one square root and six divisions, against the angle formula's
// twelve cross products and twelve square roots. Faces: abc, abd, acd, bcd (each opposite
// the vertex it lacks); edge ab lies on abc and abd, and so on.
double tet_min_sine(const double* a, const double* b, const double* c, const double* d) {
  const Vec ab = from_to(a, b), ac = from_to(a, c), ad = from_to(a, d), bc = from_to(b, c), bd = from_to(b, d);
  const Vec cd = from_to(c, d);
  const Vec n_abc = cross(ab, ac), n_abd = cross(ab, ad), n_acd = cross(ac, ad), n_bcd = cross(bc, bd);
  const double six_volume = dot(n_abc, ad);
  const double abc = dot(n_abc, n_abc), abd = dot(n_abd, n_abd), acd = dot(n_acd, n_acd), bcd = dot(n_bcd, n_bcd);
  if (six_volume == 0 || abc == 0 || abd == 0 || acd == 0 || bcd == 0) return 0;  // flat or collapsed
  const double least = std::min({dot(ab, ab) / (abc * abd), dot(ac, ac) / (abc * acd), dot(ad, ad) / (abd * acd),
                                 dot(bc, bc) / (abc * bcd), dot(bd, bd) / (abd * bcd), dot(cd, cd) / (acd * bcd)});
  return std::abs(six_volume) * std::sqrt(least);
}

double tet_max_dihedral(const double* a, const double* b, const double* c, const double* d) {
  return tet_extremes(a, b, c, d).max_angle;
}

}  // namespace meshswap::quality
