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

// The same value as tet_extremes(...).min_sine, without the angles (no atan2).
double tet_min_sine(const double* a, const double* b, const double* c, const double* d) {
  double min_sine = std::numeric_limits<double>::infinity();
  for (const ScaledSinCos& x : tet_dihedral_sincos(a, b, c, d)) min_sine = std::min(min_sine, x.sine());
  return min_sine;
}

double tet_max_dihedral(const double* a, const double* b, const double* c, const double* d) {
  return tet_extremes(a, b, c, d).max_angle;
}

}  // namespace meshswap::quality
