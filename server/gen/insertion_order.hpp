#pragma once
// The order in which random points are inserted: BRIO (biased randomized insertion order,
// Amenta, Choi and Rote 2003). The points arrive i.i.d., so any fixed block of them is a random
// sample. Rounds are blocks of draw order, [0, b), [b, 8b), [8b, 64b), ..., [n/8, n): each
// round holds 7/8 of the points inserted by its end. Each round is sorted along a Hilbert
// curve, the direction alternating so that a round starts near where the previous one ended.
//
// Why: in draw order a walk crosses the whole mesh for every point (about 800 tets per point
// at 10^5 points); one Hilbert sort of all points gives a mesh unlike random insertion (each
// region refined to the end before the next one starts: 74% of tets below normalized volume
// 1e-3 against 45%) and still long walks. With BRIO every round is a random sample of the
// whole cube, so the mesh's statistics stay those of random insertion (45-47%), and within a
// round a point is near the one before it. Growing rounds by 8 rather than 2 makes walks a
// quarter shorter (87 against 115 tets per point at 10^6 points) with the same statistics.
#include <cstdint>
#include <vector>

namespace meshswap::gen {

/// A permutation of the point indices 0..n-1 (n = xyz.size() / 3) in BRIO order; the
/// coordinates must lie in (-1, 1). Equal Hilbert keys keep draw order (reversed with their round).
std::vector<std::uint32_t> brio_order(const std::vector<double>& xyz);

}  // namespace meshswap::gen
