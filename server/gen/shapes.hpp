#pragma once
// The paper's 2D test meshes (Ollivier-Gooch et al. 2007), meshed by gmsh (OpenCASCADE
// geometry, Frontal-Delaunay triangulation, uniform size), as io::MeshData of dimension 2 in
// the plane z = 0 (as io::mesh_gmsh_shape gives them, every boundary edge directed with
// the domain on its left). Good quality: the 2D swapping work degrades and
// repairs them.
//   hole_mesh:   the square [-1,1]^2 minus the disk of radius 1/2 at the origin,
//                about 4,300 triangles (4,320 with gmsh 4.8.4);
//                physicals "domain" (2: the surface), "outer" (1: the square's 4 sides),
//                "hole" (1: the circle).
//   circle_mesh: the unit disk at the origin, about 14,500 triangles (14,530 to 14,540);
//                physicals "domain" (2: the surface), "outer" (1: the circle).
// The seed becomes gmsh's Mesh.RandomSeed (modulo 2^31 - 1), which seeds the small random
// choices of its meshers. With gmsh 4.8.4 it changes the circle mesh a little (14,530 to
// 14,540 triangles for seeds 1, 2, 3, 12345; seeds 0 and 1 agree) and the hole mesh not at all.
// The same seed always gives the same mesh (gmsh runs single-threaded here).
// Each call loads gmsh if no call has (io::mesh_gmsh_shape; std::runtime_error if it cannot be
// loaded). Not thread-safe (gmsh's state is global); each call meshes in a model of its own,
// removed before returning; the gmsh options it sets are restored.
#include <cstdint>

#include "io/mesh_data.hpp"

namespace meshswap::gen {

inline constexpr double kHoleHalfSide = 1.0;
inline constexpr double kHoleRadius = 0.5;
inline constexpr double kCircleRadius = 1.0;

io::MeshData hole_mesh(std::uint64_t seed);
io::MeshData circle_mesh(std::uint64_t seed);

}  // namespace meshswap::gen
