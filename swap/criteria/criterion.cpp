#include "criteria/criterion.hpp"

namespace meshswap::swap {
namespace {
constexpr std::array<std::pair<Criterion, const char*>, 4> kNames = {{
    {Criterion::delaunay, "delaunay"},
    {Criterion::max_min_sine, "max-min-sine"},
    {Criterion::min_max_angle, "min-max-angle"},
    {Criterion::user, "user"},
}};
}  // namespace

const char* criterion_name(Criterion c) {
  for (auto [k, name] : kNames) {
    if (k == c) return name;
  }
  return "?";
}

std::optional<Criterion> parse_criterion(std::string_view name) {
  for (auto [k, n] : kNames) {
    if (name == n) return k;
  }
  return std::nullopt;
}

}  // namespace meshswap::swap
