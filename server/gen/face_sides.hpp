#pragma once
// FaceSides: on which side of each face of a tet a point lies, exactly, with most answers from
// a floating-point filter. For the tet (x0 x1 x2 x3) and the point p,
//   of(i) = orient3d of the tet with x_i replaced by p   (+1, 0 or -1),
// i.e. +1 when p is strictly on x_i's side of the face opposite x_i. Translated to p, with
// d_j = x_j - p:  of(0) = det[d1 d2 d3], of(1) = -det[d0 d2 d3], of(2) = det[d0 d1 d3],
// of(3) = -det[d0 d1 d2]. A determinant whose magnitude exceeds Shewchuk's bound for this
// very evaluation (rounded differences included), (7 + 56 eps) eps * permanent, has the
// exact sign; any other falls back to geom::orient3d. So of() is exact, and cheap because the
// differences are shared by the four faces.
//
// The bound assumes every product and sum is rounded on its own: code including this header
// must be compiled with -ffp-contract=off (no fused multiply-add).
#include <cmath>

namespace meshswap::gen {

class FaceSides {
 public:
  /// x: the tet's four corners (3 coordinates each); p: the point. Keeps the pointers.
  FaceSides(const double* const x[4], const double* p) : x_(x), p_(p) {
    for (unsigned j = 0; j < 4; ++j) {
      for (unsigned k = 0; k < 3; ++k) d_[j][k] = x[j][k] - p[k];
    }
  }

  int of(unsigned i) const {
    // The three other corners in increasing order; (-1)^i is the sign of the translation.
    const unsigned a = i == 0 ? 1 : 0, b = i <= 1 ? 2 : 1, c = i <= 2 ? 3 : 2;
    const int sign = filtered_det_sign(d_[a], d_[b], d_[c]);
    if (sign == 0) return exact(i);
    return i % 2 == 0 ? sign : -sign;
  }

 private:
  static constexpr double kEps = 0x1p-53;  // half an ulp of 1
  static constexpr double kBound = (7.0 + 56.0 * kEps) * kEps;

  // +1 / -1 when the filter is sure of det[a b c]'s sign, 0 when it is not.
  static int filtered_det_sign(const double* a, const double* b, const double* c) {
    const double bc = b[1] * c[2] - b[2] * c[1];
    const double ca = c[1] * a[2] - c[2] * a[1];
    const double ab = a[1] * b[2] - a[2] * b[1];
    const double det = a[0] * bc + b[0] * ca + c[0] * ab;
    const double permanent = (std::abs(b[1] * c[2]) + std::abs(b[2] * c[1])) * std::abs(a[0]) +
                             (std::abs(c[1] * a[2]) + std::abs(c[2] * a[1])) * std::abs(b[0]) +
                             (std::abs(a[1] * b[2]) + std::abs(a[2] * b[1])) * std::abs(c[0]);
    const double bound = kBound * permanent;
    if (det > bound) return 1;
    if (-det > bound) return -1;
    return 0;
  }

  int exact(unsigned i) const;  // geom::orient3d on the original points

  const double* const* x_;
  const double* p_;
  double d_[4][3];
};

}  // namespace meshswap::gen
