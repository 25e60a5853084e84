#include "db/cavity_check.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "db/error.hpp"

namespace meshswap::db {

namespace {
using Facet = std::array<std::uint32_t, 3>;  // vertex slots, outward order (2D: the first 2)
}  // namespace

struct CavityChecker::Named {
  FacetIndex::Key key;
  Facet outward;
  int uses = 1;
  std::uint32_t slot = MeshDb::kNone;  // old cells' facets: the facet's slot
  bool matched = false;                // a kept facet some new cell names
  bool one_sided = false;              // named twice from the same side: the cells overlap
};

namespace {

using Named = CavityChecker::Named;

/// Whether b is a as seen from the same side: the same cyclic order (2D: the same order).
bool same_side(const Facet& a, const Facet& b, int dim) {
  if (dim == 2) return a[0] == b[0] && a[1] == b[1];
  for (int r = 0; r < 3; ++r) {
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
  }
  return false;
}

Named* find_named(std::vector<Named>& list, const FacetIndex::Key& key) {
  for (Named& n : list) {
    if (FacetIndex::same_key(n.key, key)) return &n;
  }
  return nullptr;
}

/// Adds the cell's facets to list: a second use of a key counts on the first entry.
void name_facets(const MeshDb& db, const std::array<std::uint32_t, 4>& cell, const std::uint32_t* slots,
                 std::vector<Named>& list) {
  for (int i = 0; i <= db.dim(); ++i) {
    const Facet outward = MeshDb::facet_of_cell(db.dim(), cell, i);
    const FacetIndex::Key key = FacetIndex::key_of(outward.data(), db.dim());
    if (Named* seen = find_named(list, key)) {
      ++seen->uses;
      seen->one_sided = seen->one_sided || same_side(seen->outward, outward, db.dim());
      continue;
    }
    list.push_back({key, outward, 1, slots ? slots[i] : MeshDb::kNone, false, false});
  }
}

double volume(const MeshDb& db, const std::array<std::uint32_t, 4>& v) {
  const double* a = db.vertex_xyz(v[0]);
  const double* b = db.vertex_xyz(v[1]);
  const double* c = db.vertex_xyz(v[2]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  if (db.dim() == 2) return 0.5 * (u[0] * w[1] - u[1] * w[0]);
  const double* d = db.vertex_xyz(v[3]);
  const double t[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (w[1] * t[2] - w[2] * t[1]) - u[1] * (w[0] * t[2] - w[2] * t[0]) +
          u[2] * (w[0] * t[1] - w[1] * t[0])) / 6.0;
}

class CavityCheck {
 public:
  // The lists are the checker's work arrays: emptied here, filled by this cavity.
  CavityCheck(const MeshDb& db, ModelIndex new_boundary, const char* call, std::size_t cavity, std::vector<Named>& olds,
              std::vector<Named>& news, std::vector<const Named*>& unsure)
      : db_(db), new_boundary_(new_boundary), call_(call), cavity_(cavity), olds_(olds), news_(news), unsure_(unsure) {
    olds_.clear();
    news_.clear();
    unsure_.clear();
  }

  void old_cells(std::span<const std::uint32_t> cells) {
    if (cells.empty()) fail("it has no old cell");
    const ModelIndex region = db_.cell_class(cells[0]);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::uint32_t c = cells[i];
      if (std::find(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(i), c) != cells.begin() + static_cast<std::ptrdiff_t>(i)) {
        fail("an old cell is named twice");
      }
      if (db_.cell_class(c) != region) fail("its old cells are in different regions");
      name_facets(db_, db_.cell_vertices(c), db_.cell_facets(c).data(), olds_);
      old_volume_ += volume(db_, db_.cell_vertices(c));
      grow_box(db_.cell_vertices(c));
    }
    for (const Named& n : olds_) {
      if (n.uses > 2) fail("a facet is on three old cells");
    }
  }

  void new_cells(std::span<const std::array<std::uint32_t, 4>> cells) {
    if (cells.empty()) fail("it has no new cell");
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const auto& v = cells[k];
      const int n = db_.dim() + 1;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < i; ++j) {
          if (v[static_cast<std::size_t>(i)] == v[static_cast<std::size_t>(j)]) fail("new cell " + std::to_string(k) + " repeats a vertex");
        }
      }
      if (db_.orientation_of(v.data()) <= 0) fail("new cell " + std::to_string(k) + " would be inverted or flat");
      // A new cell equal to one outside the cavity is caught by facets(): such a cell lies
      // beyond every kept facet it shares (the wrong side) and on facets outside the cavity.
      name_facets(db_, v, nullptr, news_);
      new_volume_ += volume(db_, v);
    }
  }

  void facets() {
    for (const Named& n : news_) {
      if (n.uses > 2) fail("a facet would be on three new cells");
      Named* old = find_named(olds_, n.key);
      const bool inner = old && old->uses == 2;
      if (n.uses == 2) {
        if (n.one_sided) fail("two new cells overlap across a facet");
        if (old && !inner) fail("two new cells would meet on a facet of another cell");
        if (!old) unsure_.push_back(&n);
        continue;
      }
      if (old && !inner) {
        if (!same_side(old->outward, n.outward, db_.dim())) fail("a new cell covers a facet of the cavity from outside");
        old->matched = true;
        continue;
      }
      if (!old) unsure_.push_back(&n);
      ++new_boundary_facets_;
    }
    for (const Named& o : olds_) {
      if (o.uses != 1 || o.matched) continue;
      if (db_.facet_cells(o.slot)[1] != MeshDb::kNone) fail("the new cells leave a facet of the cavity uncovered");
      if (db_.facet_class(o.slot) != new_boundary_) fail("a boundary facet it replaces is not on the model face given");
      ++dropped_boundary_facets_;
    }
    if ((new_boundary_facets_ > 0) != (dropped_boundary_facets_ > 0)) fail("its new cells do not fill the cavity");
    if (new_boundary_facets_ > 0 && (!db_.model().valid(new_boundary_) || db_.model().dim_of(new_boundary_) != db_.dim() - 1)) {
      fail("new boundary facets need a model entity of dimension " + std::to_string(db_.dim() - 1));
    }
    facets_elsewhere();
  }

  // A new facet that is not the cavity's must not be in the mesh already. It need not be
  // looked up when the new cells keep the cavity's boundary: then every new cell is
  // positive and the new cells' boundary is the old cells' (each kept facet covered once,
  // from the old side; every other facet twice, from opposite sides), so the new cells
  // cover each point of the cavity exactly once and nothing outside it. A new facet is then
  // inside the cavity, where no cell of the (valid) mesh around it has a facet. So each is
  // looked up only where that does not hold: a boundary reconfiguration changes the
  // boundary, and a facet on no cell may lie anywhere.
  void facets_elsewhere() const {
    if (new_boundary_facets_ == 0 && db_.facets_on_no_cell() == 0) return;
    for (const Named* n : unsure_) {
      if (db_.find_facet(n->key.data()) == MeshDb::kNone) continue;
      fail(n->uses == 2 ? "two new cells would meet on a facet of another cell"
                        : "a new cell would touch a facet outside the cavity");
    }
  }

  // Each volume is a rounded determinant, off by ~1e-16 L^d for a cavity of extent L: the
  // tolerance is far above that and far below any cell that is not a sliver.
  void volumes() const {
    double extent = 0;
    for (int k = 0; k < 3; ++k) extent = std::max(extent, hi_[k] - lo_[k]);
    const double cells = static_cast<double>(olds_.size() + news_.size());
    const double tolerance = 1e-12 * cells * extent * extent * (db_.dim() == 3 ? extent : 1.0);  // extent^dim
    if (std::abs(new_volume_ - old_volume_) > tolerance) fail("the new cells do not fill the cavity's volume");
  }

 private:
  void grow_box(const std::array<std::uint32_t, 4>& v) {
    for (int i = 0; i <= db_.dim(); ++i) {
      const double* p = db_.vertex_xyz(v[static_cast<std::size_t>(i)]);
      for (int k = 0; k < 3; ++k) {
        lo_[k] = std::min(lo_[k], p[k]);
        hi_[k] = std::max(hi_[k], p[k]);
      }
    }
  }

  [[noreturn]] void fail(const std::string& reason) const {
    throw DbError(ErrorCode::entity_creation_error, call_, "cavity " + std::to_string(cavity_) + ": " + reason);
  }

  const MeshDb& db_;
  ModelIndex new_boundary_;
  const char* call_;
  std::size_t cavity_;
  std::vector<Named>& olds_;
  std::vector<Named>& news_;
  std::vector<const Named*>& unsure_;  // new facets not the cavity's (facets_elsewhere)
  double old_volume_ = 0, new_volume_ = 0;
  double lo_[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi_[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};  // old cells' box
  int new_boundary_facets_ = 0, dropped_boundary_facets_ = 0;
};

}  // namespace

CavityChecker::CavityChecker() = default;
CavityChecker::~CavityChecker() = default;

void CavityChecker::check(const MeshDb& db, std::span<const std::uint32_t> old_cells,
                          std::span<const std::array<std::uint32_t, 4>> new_cells, ModelIndex new_boundary,
                          const char* call, std::size_t cavity) {
  CavityCheck check(db, new_boundary, call, cavity, olds_, news_, unsure_);
  check.old_cells(old_cells);
  check.new_cells(new_cells);
  check.facets();
  check.volumes();
}

}  // namespace meshswap::db
