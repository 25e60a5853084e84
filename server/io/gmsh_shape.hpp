#pragma once
// GmshShape: a plane shape for gmsh to mesh into triangles (OpenCASCADE geometry,
// Frontal-Delaunay, one size throughout, first order), in the plane z = 0:
//   square_minus_disk: the square [-half_side, half_side]^2 minus the disk of `radius` at the
//                      origin; physicals "domain" (2: the surface), "outer" (1: the square's
//                      sides), "hole" (1: the circle);
//   disk:              the disk of `radius` at the origin; physicals "domain" (2), "outer" (1).
// `seed` becomes gmsh's Mesh.RandomSeed (modulo 2^31 - 1). gmsh runs single-threaded, so one
// shape always gives the same mesh.
#include <cstdint>

namespace meshswap::io {

struct GmshShape {
  enum class Kind { square_minus_disk, disk };
  Kind kind = Kind::disk;
  double half_side = 0;  ///< square_minus_disk only
  double radius = 1;
  double size = 0.1;     ///< gmsh's Mesh.MeshSizeMin and MeshSizeMax
  std::uint64_t seed = 0;
};

}  // namespace meshswap::io
