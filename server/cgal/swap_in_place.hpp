#pragma once
// meshswap's swap on a CGAL user's own C3T3, in place: the call a CGAL program makes (see
// examples/cgal_mesh_3/). Any Mesh_complex_3_in_triangulation_3 whose vertices and cells
// carry time stamps (Mesh_3's do) will do; the complex's subdomain and surface patch
// indices are kept as they are (interfaces and boundary never change, or with
// boundary_mutable the coplanar boundary facets of one patch are reconnected).
//
//   meshswap::cgal::swap_in_place(c3t3, {Criterion::delaunay, Criterion::max_min_sine});
#include <initializer_list>
#include <stdexcept>

#include "cgal_view_3d.hpp"
#include "swap3d/swapper3d.hpp"

namespace meshswap::cgal {

/// True when every cell beyond the complex's boundary is an infinite cell (a mesh loaded
/// from a file is so; Mesh_3's output has finite cells outside its domain).
template <typename C3t3>
bool boundary_on_infinite_cells(const C3t3& c3t3) {
  const auto& tr = c3t3.triangulation();
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    for (int i = 0; i < 4; ++i) {
      const auto n = c->neighbor(i);
      if (!c3t3.is_in_complex(n) && !tr.is_infinite(n)) return false;
    }
  }
  return true;
}

/// Each criterion in turn (settings.choice's criterion is set for each), until no swap
/// improves the mesh. A boundary swap needs infinite cells beyond the boundary:
/// std::invalid_argument if settings.boundary_mutable is asked where there are none.
template <typename C3t3>
swap::Swap3DResult swap_in_place(C3t3& c3t3, std::initializer_list<swap::Criterion> criteria,
                                 swap::Swap3DSettings settings = {}) {
  if (settings.boundary_mutable && !boundary_on_infinite_cells(c3t3))
    throw std::invalid_argument("boundary_mutable: finite cells outside the complex lie on its boundary");
  CgalView3D<C3t3> view(c3t3);
  swap::Swap3DResult total;
  for (swap::Criterion c : criteria) {
    settings.choice.criterion = c;
    swap::Swapper3D<CgalView3D<C3t3>> swapper(view, settings);
    const swap::Swap3DResult r = swapper.swap_all();
    total.swaps += r.swaps;
    total.flips += r.flips;
    total.passes += r.passes;
    for (const auto& [kind, n] : r.by_kind) total.by_kind[kind] += n;
    total.pass_limit_hit = total.pass_limit_hit || r.pass_limit_hit;
    total.deadline_hit = total.deadline_hit || r.deadline_hit;
  }
  return total;
}

}  // namespace meshswap::cgal
