#pragma once
// Angles of one cell, from its vertex coordinates (each a pointer to x, y, z; a 2D triangle
// has z = 0). Triangles: the 3 interior angles. Tets: the 6 interior dihedral angles.
// Every angle is computed as a ScaledSinCos and only then turned into radians (atan2) or a
// sine (a ratio), never through acos: no NaN and no lost digits for nearly flat cells.
// Any orientation is accepted; a degenerate cell (a zero-length side) gives angles 0 or π.
#include <array>
#include <cmath>

namespace meshswap::quality {

/// An angle θ in [0, π] as (s, c) = r·(sin θ, cos θ) with r ≥ 0.
struct ScaledSinCos {
  double s;  // >= 0
  double c;
  double radians() const {  // 0 when r = 0, where atan2(0, -0) would be π
    return s == 0.0 && c == 0.0 ? 0.0 : std::atan2(s, c);
  }
  double sine() const {  // 0 when r = 0
    const double r = std::sqrt(s * s + c * c);
    return r > 0 ? s / r : 0.0;
  }
};

/// Vertex order of the 6 tet edges; every 6-array below follows it. The dihedral at edge
/// {i, j} is the angle between the two faces through that edge (faces opposite k and l).
inline constexpr std::array<std::array<int, 2>, 6> kTetEdges = {
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

/// [0] at a, [1] at b, [2] at c.
std::array<ScaledSinCos, 3> triangle_sincos(const double* a, const double* b, const double* c);
std::array<ScaledSinCos, 6> tet_dihedral_sincos(const double* a, const double* b,
                                                const double* c, const double* d);

/// Radians, [0] at a, [1] at b, [2] at c; they sum to π up to rounding.
std::array<double, 3> triangle_angles(const double* a, const double* b, const double* c);
/// Radians, in kTetEdges order.
std::array<double, 6> tet_dihedral_angles(const double* a, const double* b, const double* c,
                                          const double* d);

/// The summary of one cell's angles (triangle angles or tet dihedrals), radians and [0, 1].
struct AngleExtremes {
  double min_angle;
  double max_angle;
  double min_sine;  // min over the angles' sines: small for angles near 0 and near π alike
};
AngleExtremes triangle_extremes(const double* a, const double* b, const double* c);
AngleExtremes tet_extremes(const double* a, const double* b, const double* c, const double* d);

/// The swap criteria's cell values. Max-min sine maximizes the smallest min_sine over the
/// cells involved; min-max angle minimizes the largest max_angle.
double triangle_min_sine(const double* a, const double* b, const double* c);
double triangle_max_angle(const double* a, const double* b, const double* c);
/// tet_extremes(...).min_sine up to rounding (from face areas and edge lengths: cheaper).
double tet_min_sine(const double* a, const double* b, const double* c, const double* d);
double tet_max_dihedral(const double* a, const double* b, const double* c, const double* d);

}  // namespace meshswap::quality
