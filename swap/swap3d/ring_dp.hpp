#pragma once
// The edge swap's choice by dynamic programming over sub-polygons (Klincsek's algorithm, as
// in Shewchuk's Stellar), O(N^3), for rings too large for the tables.
#include <optional>

#include "swap3d/edge_ring.hpp"
#include "swap3d/ring_triangle.hpp"

namespace meshswap::swap {

inline constexpr int kMaxDpRing = 33;  // an open ring of 32 tets (edge_star.hpp's kMaxStarRing)

/// best_ring_triangulation's dynamic_programming method. Precondition: 3 <= N <= kMaxDpRing.
std::optional<RingChoice> best_by_dynamic_programming(const RingProblem& p);

}  // namespace meshswap::swap
