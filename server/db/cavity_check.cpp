#include "db/cavity_check.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "db/error.hpp"

namespace meshswap::db {

struct CavityChecker::Named {
  FacetIndex::Key key;
  bool odd = false;  // the cell names it by an odd permutation of its key (the other side)
  int uses = 1;
  std::uint32_t slot = MeshDb::kNone;  // old cells' facets: the facet's slot
  bool matched = false;                // a kept facet some new cell names
  bool one_sided = false;              // named twice from the same side: the cells overlap
};

namespace {

using Named = CavityChecker::Named;

/// The facet's key (its vertices sorted), and whether sorting took an odd permutation. Two
/// cells name a facet from the same side exactly when they name it by permutations of the
/// same parity (3D: the same cyclic order; 2D: the same order).
FacetIndex::Key key_and_parity(const std::array<std::uint32_t, 3>& v, int dim, bool& odd) {
  FacetIndex::Key k{v[0], v[1], dim == 3 ? v[2] : FacetIndex::kNoVertex};
  odd = false;
  // FacetIndex::key_of's sorting network, counting its transpositions.
  if (k[0] > k[1]) std::swap(k[0], k[1]), odd = !odd;
  if (k[1] > k[2]) std::swap(k[1], k[2]), odd = !odd;
  if (k[0] > k[1]) std::swap(k[0], k[1]), odd = !odd;
  return k;
}

/// A cavity's named facets, in the order first named, with an open-addressing index of their
/// keys. Invariant: the table has at least twice as many slots as the list can hold (a power
/// of two), each 0 or 1 + the place in the list of the facet whose probe sequence holds it.
class NameList {
 public:
  /// Empties the list for a cavity whose cells name at most `most` facets.
  NameList(std::vector<Named>& list, std::vector<std::uint32_t>& table, std::size_t most) : list_(list), table_(table) {
    std::size_t slots = 8;
    while (slots < 2 * most) slots *= 2;
    table_.assign(slots, 0);
    mask_ = slots - 1;
    list_.clear();
  }

  Named* find(const FacetIndex::Key& key) {
    std::size_t at = 0;
    return probe(key, at);
  }
  const std::vector<Named>& entries() const { return list_; }

  /// Adds the cell's facets: a second use of a key counts on the first entry.
  void name_facets(const MeshDb& db, const std::array<std::uint32_t, 4>& cell, const std::uint32_t* slots) {
    for (int i = 0; i <= db.dim(); ++i) {
      bool odd = false;
      const FacetIndex::Key key = key_and_parity(MeshDb::facet_of_cell(db.dim(), cell, i), db.dim(), odd);
      std::size_t at = 0;
      if (Named* seen = probe(key, at)) {
        ++seen->uses;
        seen->one_sided = seen->one_sided || seen->odd == odd;
        continue;
      }
      list_.push_back({key, odd, 1, slots ? slots[i] : MeshDb::kNone, false, false});
      table_[at] = static_cast<std::uint32_t>(list_.size());
    }
  }

 private:
  /// The entry with this key; or nullptr, and `at` the empty slot where it would go.
  Named* probe(const FacetIndex::Key& key, std::size_t& at) {
    for (at = start(key); table_[at] != 0; at = (at + 1) & mask_) {
      Named& n = list_[table_[at] - 1];
      if (FacetIndex::same_key(n.key, key)) return &n;
    }
    return nullptr;
  }

  std::size_t start(const FacetIndex::Key& key) const {
    const std::uint64_t packed = (std::uint64_t{key[0]} << 42) ^ (std::uint64_t{key[1]} << 21) ^ key[2];
    return static_cast<std::size_t>((packed * 0x9E3779B97F4A7C15ull) >> 40) & mask_;
  }

  std::vector<Named>& list_;
  std::vector<std::uint32_t>& table_;
  std::size_t mask_ = 0;
};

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
  CavityCheck(const MeshDb& db, ModelIndex new_boundary, const char* call, std::size_t cavity, std::size_t old_count,
              std::size_t new_count, CavityChecker::WorkArrays& work)
      : db_(db),
        new_boundary_(new_boundary),
        call_(call),
        cavity_(cavity),
        olds_(work.olds, work.old_table, facets_named(old_count)),
        news_(work.news, work.new_table, facets_named(new_count)),
        unsure_(work.unsure) {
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
      olds_.name_facets(db_, db_.cell_vertices(c), db_.cell_facets(c).data());
      old_volume_ += volume(db_, db_.cell_vertices(c));
      grow_box(db_.cell_vertices(c));
    }
    for (const Named& n : olds_.entries()) {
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
      news_.name_facets(db_, v, nullptr);
      new_volume_ += volume(db_, v);
    }
  }

  void facets() {
    for (const Named& n : news_.entries()) {
      if (n.uses > 2) fail("a facet would be on three new cells");
      Named* old = olds_.find(n.key);
      const bool inner = old && old->uses == 2;
      if (n.uses == 2) {
        if (n.one_sided) fail("two new cells overlap across a facet");
        if (old && !inner) fail("two new cells would meet on a facet of another cell");
        if (!old) unsure_.push_back(&n);
        continue;
      }
      if (old && !inner) {
        if (old->odd != n.odd) fail("a new cell covers a facet of the cavity from outside");
        old->matched = true;
        continue;
      }
      if (!old) unsure_.push_back(&n);
      ++new_boundary_facets_;
    }
    for (const Named& o : olds_.entries()) {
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
    const double cells = static_cast<double>(olds_.entries().size() + news_.entries().size());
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

  std::size_t facets_named(std::size_t cells) const { return cells * static_cast<std::size_t>(db_.dim() + 1); }

  const MeshDb& db_;
  ModelIndex new_boundary_;
  const char* call_;
  std::size_t cavity_;
  NameList olds_, news_;  // the facets named by the old cells, and by the new ones
  std::vector<const Named*>& unsure_;  // new facets not the cavity's (facets_elsewhere)
  double old_volume_ = 0, new_volume_ = 0;
  double lo_[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi_[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};  // old cells' box
  int new_boundary_facets_ = 0, dropped_boundary_facets_ = 0;
};

// Whether the first three vertices of cell are (a, b, c) in some rotation.
bool is_rotation_of(const std::array<std::uint32_t, 4>& cell, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  for (std::size_t k = 0; k < 3; ++k) {
    if (cell[k] == a && cell[(k + 1) % 3] == b && cell[(k + 2) % 3] == c) return true;
  }
  return false;
}

// Where c0 and c1 share a facet: its place in each cell (-1, -1 when they share none).
std::pair<int, int> shared_facet(const MeshDb& db, std::uint32_t c0, std::uint32_t c1) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (db.cell_facets(c0)[static_cast<std::size_t>(i)] == db.cell_facets(c1)[static_cast<std::size_t>(j)]) return {i, j};
    }
  }
  return {-1, -1};
}

}  // namespace

bool is_plain_edge_flip(const MeshDb& db, std::span<const std::uint32_t> old_cells,
                        std::span<const std::array<std::uint32_t, 4>> new_cells) {
  if (db.dim() != 2 || old_cells.size() != 2 || new_cells.size() != 2 || db.facets_on_no_cell() != 0) return false;
  const std::uint32_t c0 = old_cells[0], c1 = old_cells[1];
  if (c0 == c1 || db.cell_class(c0) != db.cell_class(c1)) return false;
  const auto [i, j] = shared_facet(db, c0, c1);
  if (i < 0) return false;
  // Facet i of a cell is its vertices i + 1, i + 2, with the cell on its left (facet_of_cell);
  // the cells on a facet's two sides name it in opposite directions, so c1 names it (q p).
  const auto& v0 = db.cell_vertices(c0);
  const auto at = [](const std::array<std::uint32_t, 4>& v, int k) { return v[static_cast<std::size_t>(k % 3)]; };
  const std::uint32_t r = at(v0, i), p = at(v0, i + 1), q = at(v0, i + 2), s = at(db.cell_vertices(c1), j);
  const auto is_new_cell = [&](const std::array<std::uint32_t, 4>& a, const std::array<std::uint32_t, 4>& b) {
    return is_rotation_of(a, r, p, s) && is_rotation_of(b, s, q, r);
  };
  if (!is_new_cell(new_cells[0], new_cells[1]) && !is_new_cell(new_cells[1], new_cells[0])) return false;
  return db.orientation_of(new_cells[0].data()) > 0 && db.orientation_of(new_cells[1].data()) > 0;
}

CavityChecker::CavityChecker() = default;
CavityChecker::~CavityChecker() = default;

void CavityChecker::check(const MeshDb& db, std::span<const std::uint32_t> old_cells,
                          std::span<const std::array<std::uint32_t, 4>> new_cells, ModelIndex new_boundary,
                          const char* call, std::size_t cavity) {
  if (is_plain_edge_flip(db, old_cells, new_cells)) return;
  check_in_full(db, old_cells, new_cells, new_boundary, call, cavity);
}

void CavityChecker::check_in_full(const MeshDb& db, std::span<const std::uint32_t> old_cells,
                                  std::span<const std::array<std::uint32_t, 4>> new_cells, ModelIndex new_boundary,
                                  const char* call, std::size_t cavity) {
  CavityCheck check(db, new_boundary, call, cavity, old_cells.size(), new_cells.size(), work_);
  check.old_cells(old_cells);
  check.new_cells(new_cells);
  check.facets();
  check.volumes();
}

}  // namespace meshswap::db
