#include "cgal_cavity_check_3.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "db/error.hpp"

namespace meshswap::cgal {

namespace {

using Cell = CgalEntities3::Cell;
using Vertex = CgalEntities3::Vertex;
using Face = CgalEntities3::Face;

/// A facet as one cell names it: its key, the side the cell sees it from (its vertices in
/// rising address order facing out of the cell or not), and the cell's index of it.
struct Named {
  Face key;
  bool out = false;
  Cell cell;
  int index = 0;
};

/// Facet i of a positive cell on vertices v (its other vertices in rising local order face
/// out of the cell when i is even), keyed by its vertices in rising address order.
Named named(const std::array<Vertex, 4>& v, int i, Cell cell) {
  std::array<Vertex, 3> local{};
  for (int j = 0, n = 0; j < 4; ++j)
    if (j != i) local[static_cast<std::size_t>(n++)] = v[static_cast<std::size_t>(j)];
  const auto before = [](const Vertex& a, const Vertex& b) { return &*a < &*b; };
  const int inversions = before(local[1], local[0]) + before(local[2], local[0]) + before(local[2], local[1]);
  return {Face{rising(local[0], local[1], local[2]), cell}, (i % 2 == 0) != (inversions % 2 == 1), cell, i};
}

/// Keys in rising order of their vertices' addresses: the lists are sorted so, and searched.
bool key_before(const Face& a, const Face& b) {
  for (std::size_t k = 0; k < 3; ++k)
    if (a.v[k] != b.v[k]) return &*a.v[k] < &*b.v[k];
  return false;
}

/// The entries of a sorted list named by `key`.
std::span<const Named> named_by(const std::vector<Named>& list, const Face& key) {
  const auto less = [](const Named& n, const Face& k) { return key_before(n.key, k); };
  const auto first = std::lower_bound(list.begin(), list.end(), key, less);
  auto last = first;
  while (last != list.end() && last->key == key) ++last;
  return {first, last};
}

std::size_t count_of(const std::vector<Named>& list, const Face& key) { return named_by(list, key).size(); }

const Named* first_of(const std::vector<Named>& list, const Face& key) {
  const auto named = named_by(list, key);
  return named.empty() ? nullptr : &named.front();
}

double volume(const std::array<Vertex, 4>& v) {
  return CGAL::volume(v[0]->point().point(), v[1]->point().point(), v[2]->point().point(), v[3]->point().point());
}

class Check {
 public:
  Check(CgalEntities3& mesh, const std::string& where) : mesh_(mesh), where_(where) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw db::DbError(db::ErrorCode::entity_creation_error, where_, why);
  }

  void old_cells(std::span<const Cell> cells) {
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (std::find(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(k), cells[k]) !=
          cells.begin() + static_cast<std::ptrdiff_t>(k))
        fail("an old cell named twice");
      if (cells[k]->subdomain_index() != cells[0]->subdomain_index()) fail("the old cells are of different regions");
      const auto v = mesh_.view().cell_vertices(cells[k]);
      old_volume_ += volume(v);
      extend(v);
      for (int i = 0; i < 4; ++i) olds_.push_back(named(v, i, cells[k]));
    }
  }

  void new_cells(std::span<const std::array<Vertex, 4>> cells) {
    for (const auto& v : cells) {
      for (std::size_t a = 0; a < 4; ++a)
        for (std::size_t b = a + 1; b < 4; ++b)
          if (v[a] == v[b]) fail("a new cell names one vertex twice");
      if (CGAL::orientation(v[0]->point().point(), v[1]->point().point(), v[2]->point().point(),
                            v[3]->point().point()) != CGAL::POSITIVE)
        fail("a new cell is not positively oriented (CGAL's exact orientation)");
      new_volume_ += volume(v);
      extend(v);
      for (int i = 0; i < 4; ++i) news_.push_back(named(v, i, Cell()));
    }
  }

  void facets(const CgalEntities3::Model& new_boundary) {
    const auto by_key = [](const Named& a, const Named& b) { return key_before(a.key, b.key); };
    std::sort(olds_.begin(), olds_.end(), by_key);
    std::sort(news_.begin(), news_.end(), by_key);
    bool new_boundary_facets = false, replaced_boundary_facets = false;
    for (const Named& n : news_) {
      const auto twins = named_by(news_, n.key);
      const std::size_t times = twins.size(), in_old = count_of(olds_, n.key);
      if (times > 2) fail("a facet on three new cells");
      if (times == 2) {
        const Named& other = &twins[0] == &n ? twins[1] : twins[0];
        if (other.out == n.out) fail("two new cells on one side of a facet");
        if (in_old == 1) fail("a boundary facet of the cavity inside the new cells");
        if (in_old == 0 && mesh_.view().is_live(n.key)) fail("a new facet already in the mesh");
      } else if (in_old == 1) {
        if (first_of(olds_, n.key)->out != n.out) fail("a boundary facet of the cavity seen from its other side");
      } else {
        if (in_old == 0 && mesh_.view().is_live(n.key)) fail("a new boundary facet already in the mesh");
        new_boundary_facets = true;
      }
    }
    for (const Named& o : olds_) {
      if (count_of(olds_, o.key) != 1 || first_of(news_, o.key)) continue;
      replaced(o, new_boundary);
      replaced_boundary_facets = true;
    }
    if (new_boundary_facets != replaced_boundary_facets)
      fail(new_boundary_facets ? "new boundary facets, but no boundary facet of the cavity is replaced"
                               : "a boundary facet of the cavity left with no cell, but no new boundary facet");
    if (new_boundary_facets && new_boundary.patch == 0)
      fail("a boundary reconfiguration without its model face (newBoundaries)");
  }

  // Each volume is a rounded determinant, off by ~1e-16 L^3 for a cavity of extent L: the
  // tolerance (db/cavity_check.cpp's) is far above that and far below any cell that is not a
  // sliver.
  void volumes() const {
    double extent = 0;
    for (std::size_t k = 0; k < 3; ++k) extent = std::max(extent, hi_[k] - lo_[k]);
    const double cells = static_cast<double>(olds_.size() + news_.size()) / 4;
    if (std::abs(new_volume_ - old_volume_) > 1e-12 * cells * extent * extent * extent)
      fail("the new cells do not fill the cavity's volume");
  }

 private:
  void extend(const std::array<Vertex, 4>& cell) {
    for (const Vertex& v : cell) {
      const auto p = mesh_.view().coords(v);
      for (std::size_t k = 0; k < 3; ++k) lo_[k] = std::min(lo_[k], p[k]), hi_[k] = std::max(hi_[k], p[k]);
    }
  }

  // A boundary facet of the cavity that no new cell has: on the mesh's boundary, on the
  // model face, with the infinite cell beyond it that the replacement replaces.
  void replaced(const Named& o, const CgalEntities3::Model& new_boundary) const {
    const Cell beyond = o.cell->neighbor(o.index);
    if (mesh_.mesh().c3t3.is_in_complex(beyond)) fail("a facet inside the mesh left with no cell");
    if (!mesh_.mesh().c3t3.triangulation().is_infinite(beyond))
      fail("a boundary facet replaced where a finite cell outside the complex lies beyond it");
    if (o.cell->surface_patch_index(o.index) != new_boundary.patch)
      fail("a boundary facet replaced that is not on the model face given (newBoundaries)");
  }

  CgalEntities3& mesh_;
  const std::string& where_;
  std::vector<Named> olds_, news_;
  double old_volume_ = 0, new_volume_ = 0;
  std::array<double, 3> lo_{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi_{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
};

}  // namespace

void check_cgal_cavity(CgalEntities3& mesh, std::span<const Cell> old_cells,
                       std::span<const std::array<Vertex, 4>> new_cells, const CgalEntities3::Model& new_boundary,
                       const std::string& where) {
  Check check(mesh, where);
  if (old_cells.empty() || new_cells.empty()) check.fail("a cavity needs old and new cells");
  check.old_cells(old_cells);
  check.new_cells(new_cells);
  check.facets(new_boundary);
  check.volumes();
}

}  // namespace meshswap::cgal
