#include "gen/face_sides.hpp"

#include "geometry/predicates.hpp"

namespace meshswap::gen {

int FaceSides::exact(unsigned i) const {
  const double* corner[4] = {x_[0], x_[1], x_[2], x_[3]};
  corner[i] = p_;
  return geom::orient3d(corner[0], corner[1], corner[2], corner[3]);
}

}  // namespace meshswap::gen
