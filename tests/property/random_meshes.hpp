#pragma once
// Random meshes for the property tests: sizes and shapes drawn from a seed, so a failure names
// its seed and is reproduced by it.
//   cube(seed, regions)    gen::random_cube of 20 up to max_points random points; with 2
//                          regions, the tets on one side of a random plane through the cube
//                          (by centroid) become region (3, 2)
//   square(seed, regions)  a random nx x ny grid of the square [-1,1]^2, each square cut along
//                          a random diagonal, interior vertices jittered; with 2 regions, the
//                          triangles on one side of a random line become region (2, 2)
// Boundary and interface classification are inferred (io/infer_classification.hpp): the flat
// sides of the cube or the square are the model faces (curves), the interface between the
// regions another set of them.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/mesh_data.hpp"

namespace meshswap::testing {

io::MeshData random_cube_mesh(std::uint64_t seed, int regions, std::size_t max_points = 400);
io::MeshData random_square_mesh(std::uint64_t seed, int regions);

/// "3D, 2 regions, 412 vertices, 2,241 cells" for failure messages.
std::string describe(const io::MeshData& mesh);

}  // namespace meshswap::testing
