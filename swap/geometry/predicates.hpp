#pragma once
// Exact geometric predicates (CGAL's filtered exact kernel): the sign is always right, so no
// decision made on it can invert a cell or loop on a tie. Points are 3 doubles (x, y, z); the
// 2D predicates read x and y only.
namespace meshswap::geom {

/// +1 if (a, b, c) turn counter-clockwise, -1 clockwise, 0 collinear.
int orient2d(const double* a, const double* b, const double* c);

/// +1 if det[b-a, c-a, d-a] > 0 (the tet a b c d has positive volume), -1 if < 0, 0 coplanar.
int orient3d(const double* a, const double* b, const double* c, const double* d);

/// For counter-clockwise (a, b, c): +1 if d is strictly inside their circumcircle,
/// -1 strictly outside, 0 on it.
int incircle(const double* a, const double* b, const double* c, const double* d);

/// For positively oriented (a, b, c, d): +1 if e is strictly inside their circumsphere,
/// -1 strictly outside, 0 on it.
int insphere(const double* a, const double* b, const double* c, const double* d, const double* e);

}  // namespace meshswap::geom
