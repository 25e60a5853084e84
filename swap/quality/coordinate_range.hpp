#pragma once
// The coordinates meshswap's floating-point measures take. The exact predicates (orientation,
// insphere) take any finite doubles, but the measures do not: the swap's minimum sine
// (angles.cpp, tet_min_sine) divides squared areas, products of eight coordinate differences;
// the statistics and the inferred boundary's normals multiply four. Near 1e308 those products
// overflow (a minimum dihedral of inf, a swap choosing at random); near 1e-300 they underflow
// to 0 (a cube's six sides one flat face). Within this range a product of eight lies between
// 1e-288 and 1e241 even for cells a million times smaller than the mesh, so every measure is
// what it is at scale 1 (exactly so for a scale that is a power of 2). Beyond it a mesh is
// refused, never measured wrongly.
namespace meshswap::quality {

/// No coordinate larger in magnitude.
inline constexpr double kLargestCoordinate = 1e30;
/// No mesh smaller across (its bounding box's longest side).
inline constexpr double kSmallestExtent = 1e-30;

}  // namespace meshswap::quality
