#include "swap3d/face_shape.hpp"

#include "geometry/predicates.hpp"

namespace meshswap::swap {

FaceGeometry classify_face(const Point& a, const Point& b, const Point& c, const Point& d, const Point& e) {
  const std::array<int, 3> sigma = {geom::orient3d(a.data(), b.data(), e.data(), d.data()),
                                    geom::orient3d(b.data(), c.data(), e.data(), d.data()),
                                    geom::orient3d(c.data(), a.data(), e.data(), d.data())};
  int negative = 0, zero = 0, which = -1;
  for (int k = 0; k < 3; ++k) {
    if (sigma[static_cast<std::size_t>(k)] < 0) ++negative, which = k;
    if (sigma[static_cast<std::size_t>(k)] == 0) ++zero, which = k;
  }
  if (negative == 0 && zero == 0) return {FaceShape::crosses_inside, -1};
  if (negative == 1 && zero == 0) return {FaceShape::beyond_edge, which};
  if (negative == 0 && zero == 1) return {FaceShape::coplanar_with_edge, which};
  return {FaceShape::unswappable, -1};
}

}  // namespace meshswap::swap
