// make_cgal_medit: a two-material mesh made by CGAL's Mesh_3, written by CGAL's own Medit
// writer, for the corpus test (files written by the field's tools). Also reads a Medit file
// back with CGAL, as a CGAL user would read meshswap's output.
//
//   make_cgal_medit OUT.mesh [--size H] [--exude EXUDED.mesh]
//       meshes a ball cut in two by a plane (subdomains 1 and 2, meeting on a disc) with Mesh_3's
//       optimisers off (no Lloyd, ODT, perturbation or exudation),
//       writes it with output_to_medit (each surface facet twice, once per side); with
//       --exude, then runs CGAL's exude_mesh_3 on it, writes that too and prints its seconds.
//   make_cgal_medit --check IN.mesh
//       reads IN.mesh with CGAL::IO::read_MEDIT, checks that its data structure is valid and
//       every cell positive, and
//       prints "cells N subdomains a,b,..." (the cells of the complex and their indices).
// Exit codes: 0 ok, 1 CGAL refused the file or the triangulation is not valid, 2 usage.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/File_medit.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_3/tet_soup_to_c3t3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/exude_mesh_3.h>
#include <CGAL/make_mesh_3.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <set>
#include <string>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Domain = CGAL::Labeled_mesh_domain_3<Kernel>;
using Triangulation = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using Complex = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation>;
using Criteria = CGAL::Mesh_criteria_3<Triangulation>;
// CGAL's Medit reader needs surface patch indices it can read from a stream (ints, not the
// pairs of subdomains the labeled domain makes): a complex of its own for reading.
using ReadDomain = CGAL::Labeled_mesh_domain_3<Kernel, int, int>;
using ReadTriangulation = CGAL::Mesh_triangulation_3<ReadDomain, CGAL::Default, CGAL::Sequential_tag>::type;
using ReadComplex = CGAL::Mesh_complex_3_in_triangulation_3<ReadTriangulation>;

/// The unit ball cut by the plane x = 0.2: 1 on the side x < 0.2, 2 on the other, 0 (outside)
/// beyond the sphere. The materials meet on a disc.
int material(const Point& p) {
  if (p.x() * p.x() + p.y() * p.y() + p.z() * p.z() >= 1.0) return 0;
  return p.x() < 0.2 ? 1 : 2;
}

bool write_medit(const Complex& c3t3, const std::string& file) {
  std::ofstream out(file);
  out.precision(17);
  CGAL::IO::output_to_medit(out, c3t3);
  out.close();
  return static_cast<bool>(out);
}

int make(const std::string& file, double size, const std::string& exuded) {
  // Mesh_3 seeds the surfaces on rays from the bounding sphere's centre, which sees the
  // spherical side of both materials.
  const Domain domain(std::function<int(const Point&)>(material), Kernel::Sphere_3(CGAL::ORIGIN, 4.0), 1e-6);
  const Criteria criteria(CGAL::parameters::facet_angle = 25, CGAL::parameters::facet_size = size,
                          CGAL::parameters::facet_distance = size / 10, CGAL::parameters::cell_radius_edge_ratio = 3,
                          CGAL::parameters::cell_size = size);
  Complex c3t3 = CGAL::make_mesh_3<Complex>(domain, criteria, CGAL::parameters::no_perturb(), CGAL::parameters::no_exude(),
                                            CGAL::parameters::no_lloyd(), CGAL::parameters::no_odt());
  if (!write_medit(c3t3, file)) return std::cerr << "make_cgal_medit: cannot write " << file << "\n", 1;
  std::cout << "cells " << c3t3.number_of_cells_in_complex() << " facets " << c3t3.number_of_facets_in_complex() << "\n";
  if (exuded.empty()) return 0;
  const auto start = std::chrono::steady_clock::now();
  CGAL::exude_mesh_3(c3t3, CGAL::parameters::time_limit = 0);
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  if (!write_medit(c3t3, exuded)) return std::cerr << "make_cgal_medit: cannot write " << exuded << "\n", 1;
  std::cout << "exude_mesh_3 seconds " << seconds.count() << "\n";
  return 0;
}

int check(const std::string& file) {
  std::ifstream in(file);
  ReadComplex c3t3;
  if (!in || !CGAL::IO::read_MEDIT(in, c3t3.triangulation()))
    return std::cerr << "make_cgal_medit: CGAL cannot read " << file << "\n", 1;
  c3t3.rescan_after_load_of_triangulation();
  // The combinatorial triangulation must be valid and every cell positive. Not the whole of
  // is_valid(): it also asks for the regular (weighted Delaunay) property, which a swap for
  // quality gives up on purpose.
  const auto& tr = c3t3.triangulation();
  if (!tr.tds().is_valid()) return std::cerr << "make_cgal_medit: " << file << ": not a valid triangulation\n", 1;
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    if (CGAL::orientation(c->vertex(0)->point().point(), c->vertex(1)->point().point(), c->vertex(2)->point().point(),
                          c->vertex(3)->point().point()) != CGAL::POSITIVE)
      return std::cerr << "make_cgal_medit: " << file << ": a cell is not positively oriented\n", 1;
  std::set<int> subdomains;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) subdomains.insert(c->subdomain_index());
  std::cout << "cells " << c3t3.number_of_cells_in_complex() << " subdomains";
  const char* sep = " ";
  for (const int s : subdomains) std::cout << sep << s, sep = ",";
  std::cout << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage = "usage: make_cgal_medit OUT.mesh [--size H] [--exude EXUDED.mesh] | --check IN.mesh\n";
  if (argc == 3 && std::string(argv[1]) == "--check") return check(argv[2]);
  if (argc < 2 || argv[1][0] == '-') return std::cerr << usage, 2;
  double size = 0.1;
  std::string exuded;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--size") size = std::atof(argv[i + 1]);
    else if (flag == "--exude") exuded = argv[i + 1];
    else return std::cerr << usage, 2;
  }
  if (argc % 2 != 0 || !(size > 0)) return std::cerr << usage, 2;
  return make(argv[1], size, exuded);
}
