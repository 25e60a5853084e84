#pragma once
// The property tests' swap plans: the options drawn from a seed (3D: boundary mutable or not,
// edge swaps and their largest ring, the attack on the bad tets or not, only around the worst
// or everywhere; recursion or not), so that a failure names its seed.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "swap_run.hpp"

namespace meshswap::testing {

inline cli::SwapPlan random_plan(std::uint64_t seed, const std::vector<swap::Criterion>& criteria) {
  std::mt19937_64 rng(seed);
  cli::SwapPlan plan;
  plan.criteria = criteria;
  plan.recursion = rng() % 4 != 0;
  plan.boundary_mutable = rng() % 2 == 0;
  plan.edge_swapping = rng() % 5 != 0;
  const int rings[] = {3, 5, 7, 10, 32};
  plan.max_edge_ring = rings[rng() % 5];
  plan.attack_worst = rng() % 4 != 0;
  if (rng() % 4 == 0) plan.only_worse_than_deg = 20.0;
  return plan;
}

/// "delaunay,max-min-sine"
inline std::string criteria_name(const std::vector<swap::Criterion>& list) {
  std::string s;
  for (swap::Criterion c : list) s += (s.empty() ? "" : ",") + std::string(swap::criterion_name(c));
  return s;
}

/// The plan's options, for failure messages.
inline std::string plan_name(const cli::SwapPlan& plan) {
  return criteria_name(plan.criteria) + (plan.recursion ? "" : " no-recursion") +
         (plan.boundary_mutable ? " boundary-mutable" : "") + " ring " + std::to_string(plan.max_edge_ring) +
         (plan.edge_swapping ? "" : " no-edge-swap") + (plan.attack_worst ? "" : " no-attack") +
         (plan.only_worse_than_deg ? " only-worse-than " + std::to_string(*plan.only_worse_than_deg) : "");
}

}  // namespace meshswap::testing
