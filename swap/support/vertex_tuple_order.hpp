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
// O(n + V). Besides the list it holds only the sorted runs (the rest of each tuple and the
// item: 12 bytes a face of the native view, 3D) while it sorts; the tuples are computed again
// rather than kept (at 10^7 tets an array of them was 250 MB at the peak of a whole run).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "support/huge_pages.hpp"

namespace meshswap::swap {

/// `items` sorted by tuple_of(item), an std::array<std::uint32_t, N> whose entries rise,
/// greatest first, in the list's own memory.
/// Precondition: no two items have the same tuple (two faces of a mesh never do).
template <std::size_t N, typename Item, typename TupleOf>
LargeVector<Item> sorted_by_vertex_tuple(LargeVector<Item> items, TupleOf tuple_of) {
  static_assert(N >= 2 && N <= 4);  // edges, faces, tets
  using Tuple = std::array<std::uint32_t, N>;
  using Rest = std::array<std::uint32_t, N - 1>;
  // Each tuple is computed twice, in the list's own order (a view's, mostly its memory's):
  // to count the runs, then to place the items, rather than kept in an array beside them.
  // start[u]: where the run of items whose tuple begins with u begins (first a count of
  // them at u + 1, the array grown to the greatest u met).
  std::vector<std::size_t> start(1, 0);
  for (const Item& item : items) {
    const std::size_t u = tuple_of(item)[0];
    if (u + 2 > start.size()) start.resize(u + 2, 0);
    ++start[u + 1];
  }
  for (std::size_t u = 1; u < start.size(); ++u) start[u] += start[u - 1];
  struct Entry {
    Rest rest;
    Item item;
  };
  LargeVector<Entry> runs(items.size());
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (const Item& item : items) {
      const Tuple t = tuple_of(item);
      Entry& e = runs[next[t[0]]++];
      std::copy(t.begin() + 1, t.end(), e.rest.begin());
      e.item = item;
    }
  }
  for (std::size_t u = 0; u + 1 < start.size(); ++u) {
    if (start[u + 1] - start[u] < 2) continue;
    std::sort(runs.begin() + static_cast<std::ptrdiff_t>(start[u]), runs.begin() + static_cast<std::ptrdiff_t>(start[u + 1]),
              [](const Entry& a, const Entry& b) { return a.rest < b.rest; });
  }
  for (std::size_t i = 0; i < runs.size(); ++i) items[runs.size() - 1 - i] = runs[i].item;
  return items;
}

/// Three (two) vertex places in rising order.
template <std::size_t N>
std::array<std::uint32_t, N> rising(std::array<std::uint32_t, N> places) {
  std::sort(places.begin(), places.end());
  return places;
}

}  // namespace meshswap::swap
