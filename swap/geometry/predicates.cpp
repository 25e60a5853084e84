#include "geometry/predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>

namespace meshswap::geom {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = Kernel::Point_2;
using P3 = Kernel::Point_3;

P2 p2(const double* p) { return {p[0], p[1]}; }
P3 p3(const double* p) { return {p[0], p[1], p[2]}; }

// A first filter in front of CGAL's for the two 3D predicates the swap asks most (orient3d,
// insphere): the determinant in doubles, trusted when it is farther from 0 than Shewchuk's
// bound on its rounding error ("Adaptive Precision Floating-Point Arithmetic and Fast Robust
// Geometric Predicates", 1997: errboundA times the permanent, the determinant with every
// term made positive); otherwise CGAL decides, exactly.
//
// Shewchuk's bound assumes rounding to nearest, the default, which CGAL's own filters restore
// after each use. It is relative: it assumes no operation under- or overflows.
//   - Underflow: a product whose result is subnormal is off by up to 2^-1075 more (sums and
//     differences are exact there). That error is carried into the determinant times the
//     other factors of its term, so the error is below the bound plus a slack: 2^-1070 (32
//     times 2^-1075) times a sum of those factors (derived at each predicate). The filter
//     answers only when the slack is at most the bound, and then against twice the bound:
//     this keeps the slack's tiny product out of the arithmetic (an operation on subnormal
//     numbers costs a hundred cycles on x86).
//   - Overflow: an infinite or NaN intermediate makes the permanent or the slack's factors
//     infinite or NaN (every product appears in the permanent, times its term's other
//     factors), and then no comparison with the bound holds: CGAL decides.
constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1
constexpr double kUnderflowUnit = 0x1p-1070;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
constexpr double kInsphereBound = (16.0 + 224.0 * kEpsilon) * kEpsilon;

/// -1, 0 or +1: the sign of det when |det| > rounding bound + underflow slack, 0 when the
/// filter cannot tell. (bound * 2^70 >= 2^-1000 * factors is bound >= 2^-1070 * factors, on
/// normal numbers.)
int trusted_sign(double det, double rounding_bound, double underflow_factors) {
  static_assert(kUnderflowUnit == 0x1p-1000 / 0x1p70);
  if (!(rounding_bound * 0x1p70 >= 0x1p-1000 * underflow_factors)) return 0;
  const double bound = 2.0 * rounding_bound;
  return det > bound ? 1 : (-det > bound ? -1 : 0);
}

/// -1, 0, +1 for det[a-d, b-d, c-d] (Shewchuk's orient3d), 0 also when the filter cannot tell.
int orient3d_filtered(const double* a, const double* b, const double* c, const double* d) {
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double adz = a[2] - d[2], bdz = b[2] - d[2], cdz = c[2] - d[2];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double adzplus = std::abs(adz), bdzplus = std::abs(bdz), cdzplus = std::abs(cdz);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * adzplus +
                           (std::abs(cdxady) + std::abs(adxcdy)) * bdzplus +
                           (std::abs(adxbdy) + std::abs(bdxady)) * cdzplus;
  // Underflow factors: 2 products a minor, each times its z; then the 3 products z * minor.
  return trusted_sign(det, kOrient3dBound * permanent, adzplus + bdzplus + cdzplus + 1.0);
}

/// -1, 0, +1 for Shewchuk's insphere(a, b, c, d, e), 0 also when the filter cannot tell.
int insphere_filtered(const double* a, const double* b, const double* c, const double* d, const double* e) {
  const double aex = a[0] - e[0], bex = b[0] - e[0], cex = c[0] - e[0], dex = d[0] - e[0];
  const double aey = a[1] - e[1], bey = b[1] - e[1], cey = c[1] - e[1], dey = d[1] - e[1];
  const double aez = a[2] - e[2], bez = b[2] - e[2], cez = c[2] - e[2], dez = d[2] - e[2];

  const double aexbey = aex * bey, bexaey = bex * aey, bexcey = bex * cey, cexbey = cex * bey;
  const double cexdey = cex * dey, dexcey = dex * cey, dexaey = dex * aey, aexdey = aex * dey;
  const double aexcey = aex * cey, cexaey = cex * aey, bexdey = bex * dey, dexbey = dex * bey;
  const double ab = aexbey - bexaey, bc = bexcey - cexbey, cd = cexdey - dexcey;
  const double da = dexaey - aexdey, ac = aexcey - cexaey, bd = bexdey - dexbey;

  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;
  const double alift = aex * aex + aey * aey + aez * aez;
  const double blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez;
  const double dlift = dex * dex + dey * dey + dez * dez;
  const double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);

  const double aezplus = std::abs(aez), bezplus = std::abs(bez), cezplus = std::abs(cez), dezplus = std::abs(dez);
  const double aexbeyplus = std::abs(aexbey), bexaeyplus = std::abs(bexaey);
  const double bexceyplus = std::abs(bexcey), cexbeyplus = std::abs(cexbey);
  const double cexdeyplus = std::abs(cexdey), dexceyplus = std::abs(dexcey);
  const double dexaeyplus = std::abs(dexaey), aexdeyplus = std::abs(aexdey);
  const double aexceyplus = std::abs(aexcey), cexaeyplus = std::abs(cexaey);
  const double bexdeyplus = std::abs(bexdey), dexbeyplus = std::abs(dexbey);
  const double permanent =
      ((cexdeyplus + dexceyplus) * bezplus + (dexbeyplus + bexdeyplus) * cezplus + (bexceyplus + cexbeyplus) * dezplus) *
          alift +
      ((dexaeyplus + aexdeyplus) * cezplus + (aexceyplus + cexaeyplus) * dezplus + (cexdeyplus + dexceyplus) * aezplus) *
          blift +
      ((aexbeyplus + bexaeyplus) * dezplus + (bexdeyplus + dexbeyplus) * aezplus + (dexaeyplus + aexdeyplus) * bezplus) *
          clift +
      ((bexceyplus + cexbeyplus) * aezplus + (cexaeyplus + aexceyplus) * bezplus + (aexbeyplus + bexaeyplus) * cezplus) *
          dlift;
  // Underflow factors: in each triple (abc ...) 2 per minor times a z, and 3 more; in each lift 3;
  // each triple's error times its lift, each lift's times its triple, and 4 more.
  const double lifts = alift + blift + clift + dlift;
  const double triples = std::abs(abc) + std::abs(bcd) + std::abs(cda) + std::abs(dab);
  return trusted_sign(det, kInsphereBound * permanent, lifts * (aezplus + bezplus + cezplus + dezplus + 1.0) + triples + 1.0);
}

}  // namespace

int orient2d(const double* a, const double* b, const double* c) {
  return static_cast<int>(CGAL::orientation(p2(a), p2(b), p2(c)));
}

// det[b-a, c-a, d-a] = -det[a-d, b-d, c-d].
int orient3d(const double* a, const double* b, const double* c, const double* d) {
  if (const int s = orient3d_filtered(a, b, c, d)) return -s;
  return static_cast<int>(CGAL::orientation(p3(a), p3(b), p3(c), p3(d)));
}

int incircle(const double* a, const double* b, const double* c, const double* d) {
  return static_cast<int>(CGAL::side_of_oriented_circle(p2(a), p2(b), p2(c), p2(d)));
}

// CGAL's oriented side is minus Shewchuk's insphere (whose positive orientation is our negative).
int insphere(const double* a, const double* b, const double* c, const double* d, const double* e) {
  if (const int s = insphere_filtered(a, b, c, d, e)) return -s;
  return static_cast<int>(CGAL::side_of_oriented_sphere(p3(a), p3(b), p3(c), p3(d), p3(e)));
}

}  // namespace meshswap::geom
