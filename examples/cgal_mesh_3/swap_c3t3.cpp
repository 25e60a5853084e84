// A CGAL user's path: mesh a two-material domain with CGAL's Mesh_3 (its own optimisers off:
// no Lloyd, ODT, perturbation or exudation), then improve two copies of the same C3T3 in
// place, each keeping every vertex: one by meshswap's swap (meshswap::cgal::swap_in_place),
// one by CGAL's exude_mesh_3 (its connectivity-only sliver remover); print the three side by
// side.
//
//   cgal_swap_c3t3 [--size H]      H: Mesh_3's facet and cell size (default 0.1)
//
// The domain: the unit ball cut by the plane x = 0.2 into materials 1 and 2. Exit 0, or 1
// when a complex is not valid afterwards (CGAL's own data structure check).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/exude_mesh_3.h>
#include <CGAL/make_mesh_3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "cgal/swap_in_place.hpp"
#include "quality/summary.hpp"

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Domain = CGAL::Labeled_mesh_domain_3<Kernel>;
using Triangulation = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using Complex = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation>;
using Criteria = CGAL::Mesh_criteria_3<Triangulation>;

int material(const Point& p) {
  if (p.x() * p.x() + p.y() * p.y() + p.z() * p.z() >= 1.0) return 0;
  return p.x() < 0.2 ? 1 : 2;
}

/// The complex's tets as flat arrays, for meshswap's quality summary.
meshswap::quality::QualitySummary quality_of(const Complex& c3t3) {
  std::vector<double> xyz;
  std::vector<std::uint32_t> cells;
  std::unordered_map<const void*, std::uint32_t> index;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    for (int k = 0; k < 4; ++k) {
      const auto v = c->vertex(k);
      const auto [it, added] = index.emplace(&*v, static_cast<std::uint32_t>(index.size()));
      if (added) xyz.insert(xyz.end(), {v->point().x(), v->point().y(), v->point().z()});
      cells.push_back(it->second);
    }
  }
  return meshswap::quality::summarize_quality(3, xyz, cells);
}

bool valid(const Complex& c3t3) {
  const auto& tr = c3t3.triangulation();
  if (!tr.tds().is_valid()) return false;
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    const auto at = [&](int k) { return c->vertex(k)->point().point(); };
    if (CGAL::orientation(at(0), at(1), at(2), at(3)) != CGAL::POSITIVE) return false;
  }
  return true;
}

double seconds_of(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  double size = 0.1;
  if (argc == 3 && std::string(argv[1]) == "--size") size = std::atof(argv[2]);
  if ((argc != 1 && argc != 3) || !(size > 0)) return std::fprintf(stderr, "usage: cgal_swap_c3t3 [--size H]\n"), 2;

  const Domain domain(std::function<int(const Point&)>(material), Kernel::Sphere_3(CGAL::ORIGIN, 4.0), 1e-6);
  const Criteria criteria(CGAL::parameters::facet_angle = 25, CGAL::parameters::facet_size = size,
                          CGAL::parameters::facet_distance = size / 10, CGAL::parameters::cell_radius_edge_ratio = 3,
                          CGAL::parameters::cell_size = size);
  const Complex meshed = CGAL::make_mesh_3<Complex>(domain, criteria, CGAL::parameters::no_perturb(),
                                                    CGAL::parameters::no_exude(), CGAL::parameters::no_lloyd(),
                                                    CGAL::parameters::no_odt());
  Complex swapped = meshed, exuded = meshed;
  std::size_t swaps = 0;
  const double swap_seconds = seconds_of([&] {
    using meshswap::swap::Criterion;
    swaps = meshswap::cgal::swap_in_place(swapped, {Criterion::delaunay, Criterion::max_min_sine}).swaps;
  });
  const double exude_seconds = seconds_of([&] { CGAL::exude_mesh_3(exuded, CGAL::parameters::time_limit = 0); });

  const auto before = quality_of(meshed), after_swap = quality_of(swapped), after_exude = quality_of(exuded);
  std::printf("Mesh_3, two materials, size %g: %zu tets; meshswap made %zu swaps\n", size, before.cells, swaps);
  std::printf("%-22s %12s %12s %14s\n", "", "Mesh_3", "meshswap", "exude_mesh_3");
  const auto row = [](const char* name, double a, double b, double c, const char* format) {
    std::printf("%-22s ", name);
    for (double x : {a, b, c}) std::printf(format, x);
    std::printf("\n");
  };
  row("min dihedral (deg)", before.min_angle_deg, after_swap.min_angle_deg, after_exude.min_angle_deg, "%12.2f ");
  row("max dihedral (deg)", before.max_angle_deg, after_swap.max_angle_deg, after_exude.max_angle_deg, "%12.2f ");
  row("tets under 10 deg", double(before.cells_min_below_10()), double(after_swap.cells_min_below_10()),
      double(after_exude.cells_min_below_10()), "%12.0f ");
  row("tets over 160 deg", double(before.cells_max_above_160()), double(after_swap.cells_max_above_160()),
      double(after_exude.cells_max_above_160()), "%12.0f ");
  row("mean min sine", before.mean_min_sine, after_swap.mean_min_sine, after_exude.mean_min_sine, "%12.4f ");
  row("seconds", 0.0, swap_seconds, exude_seconds, "%12.3f ");
  if (!valid(swapped) || !valid(exuded)) return std::fprintf(stderr, "cgal_swap_c3t3: a complex is not valid\n"), 1;
  std::printf("both complexes valid (CGAL's data structure check, every cell positive)\n");
  return 0;
}
