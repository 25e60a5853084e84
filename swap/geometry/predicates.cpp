#include "geometry/predicates.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace meshswap::geom {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = Kernel::Point_2;
using P3 = Kernel::Point_3;

P2 p2(const double* p) { return {p[0], p[1]}; }
P3 p3(const double* p) { return {p[0], p[1], p[2]}; }
}  // namespace

int orient2d(const double* a, const double* b, const double* c) {
  return static_cast<int>(CGAL::orientation(p2(a), p2(b), p2(c)));
}

int orient3d(const double* a, const double* b, const double* c, const double* d) {
  return static_cast<int>(CGAL::orientation(p3(a), p3(b), p3(c), p3(d)));
}

int incircle(const double* a, const double* b, const double* c, const double* d) {
  return static_cast<int>(CGAL::side_of_oriented_circle(p2(a), p2(b), p2(c), p2(d)));
}

int insphere(const double* a, const double* b, const double* c, const double* d, const double* e) {
  return static_cast<int>(CGAL::side_of_oriented_sphere(p3(a), p3(b), p3(c), p3(d), p3(e)));
}

}  // namespace meshswap::geom
