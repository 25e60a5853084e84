#pragma once
// The order of a pass, from the mesh alone: faces (3D) or edges (2D) sorted by their vertex
// tuples. Each is named by its vertices' places in the input (a view's input_order),
// ascending, u < v (< w), and the list runs from the greatest tuple (u, v, w) to the least.
// So what a kernel visits first depends on the mesh's vertices and cells, never on a
// database's handles, slots or iteration order (swap3d/swap_view_3d.hpp). Why from the
// greatest: found by trial, on Rand1 and Rand2 (delaunay then max-min-sine), it reached
// better meshes than from the least (fewer tets under 10 and over 160 degrees, a higher mean
// minimum sine), where ties in the worst-first queue keep this order.
//
// A counting sort on u, then each run of one u (about a dozen faces) sorted by the rest:
// O(n + V). Only u is kept per item, not its tuple: at 10^7 tets a pass's list is 2*10^7
// faces.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "support/huge_pages.hpp"

namespace meshswap::swap {

/// `items` sorted by tuple_of(item), an std::array<std::uint32_t, N> whose entries rise,
/// greatest first.
/// Precondition: no two items have the same tuple (two faces of a mesh never do).
template <std::size_t N, typename Item, typename TupleOf>
LargeVector<Item> sorted_by_vertex_tuple(const LargeVector<Item>& items, TupleOf tuple_of) {
  static_assert(N == 2 || N == 3);
  LargeVector<std::uint32_t> first(items.size());
  std::uint32_t most = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    first[i] = tuple_of(items[i])[0];
    most = std::max(most, first[i]);
  }
  // start[u]: where the run of items whose tuple begins with u begins.
  std::vector<std::size_t> start(items.empty() ? 1 : std::size_t{most} + 2, 0);
  for (std::uint32_t u : first) ++start[std::size_t{u} + 1];
  for (std::size_t u = 1; u < start.size(); ++u) start[u] += start[u - 1];
  LargeVector<Item> out(items.size());
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < items.size(); ++i) out[next[first[i]]++] = items[i];
  }
  using Rest = std::array<std::uint32_t, N - 1>;
  std::vector<std::pair<Rest, Item>> run;
  for (std::size_t u = 0; u + 1 < start.size(); ++u) {
    const std::size_t begin = start[u], end = start[u + 1];
    if (end - begin < 2) continue;
    run.clear();
    for (std::size_t i = begin; i < end; ++i) {
      const auto t = tuple_of(out[i]);
      Rest rest{};
      std::copy(t.begin() + 1, t.end(), rest.begin());
      run.emplace_back(rest, out[i]);
    }
    std::sort(run.begin(), run.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = begin; i < end; ++i) out[i] = run[i - begin].second;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

/// Three (two) vertex places in rising order.
template <std::size_t N>
std::array<std::uint32_t, N> rising(std::array<std::uint32_t, N> places) {
  std::sort(places.begin(), places.end());
  return places;
}

}  // namespace meshswap::swap
