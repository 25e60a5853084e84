#include "db/convert.hpp"

#include <algorithm>

#include "db/error.hpp"
#include "io/key_runs.hpp"

namespace meshswap::db {

GeomModel model_of(const io::MeshData& data) {
  std::vector<io::ModelEntity> by_dim = data.model;
  std::stable_sort(by_dim.begin(), by_dim.end(),
                   [](const io::ModelEntity& a, const io::ModelEntity& b) { return a.ref.dim < b.ref.dim; });
  GeomModel model;
  for (const io::ModelEntity& e : by_dim) model.add(e);
  model.physicals() = data.physicals;
  return model;
}

namespace {

/// A facet is listed in MeshData when it lies on the boundary, on an interface between two
/// regions, or on a model entity of dimension dim-1 (an embedded model face).
bool listed(const MeshDb& db, std::uint32_t f) {
  const auto& side = db.facet_cells(f);
  if (side[1] == MeshDb::kNone) return true;
  if (db.cell_class(side[0]) != db.cell_class(side[1])) return true;
  return db.model().dim_of(db.facet_class(f)) == db.dim() - 1;
}

/// Each cell facet's run in the read's sort (cell_facet_sort.hpp): the cell facets on one
/// vertex set share a run, runs numbered in key order. of_cell_facet[c*(dim+1)+i] is the run
/// of cell c's facet i, of_listed[f] the run of listed facet f.
struct FacetRuns {
  swap::LargeVector<std::uint32_t> of_cell_facet;
  std::vector<std::uint32_t> of_listed;
  std::uint32_t count = 0;
};

FacetRuns facet_runs(const io::MeshData& data, const io::detail::CellFacets& by_key) {
  const auto per = static_cast<std::size_t>(data.dim + 1);
  if (by_key.size() != data.cell_count() * per)
    throw DbError(ErrorCode::failure, "from_mesh_data", "the facet sort is not of this mesh (" + std::to_string(by_key.size()) +
                                                            " cell facets for " + std::to_string(data.cell_count()) + " cells)");
  FacetRuns runs;
  runs.of_cell_facet.resize(by_key.size());
  const auto run_at = [&](const io::detail::CellFacet& f) -> std::uint32_t& {
    return runs.of_cell_facet[f.cell() * per + static_cast<std::size_t>(f.local())];
  };
  io::detail::for_each_key_run(by_key, [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) run_at(by_key[i]) = runs.count;
    ++runs.count;
  });
  const auto m = static_cast<std::size_t>(data.dim);
  runs.of_listed.resize(data.facet_count());
  for (std::size_t f = 0; f < data.facet_count(); ++f) {
    const auto key = io::detail::facet_key(std::span(data.facets).subspan(f * m, m));
    const auto on_cell = io::detail::first_of_key(by_key, key);
    if (on_cell == by_key.end())
      throw DbError(ErrorCode::invalid_argument, "from_mesh_data", "listed facet " + std::to_string(f) + " is not a facet of any cell");
    runs.of_listed[f] = run_at(*on_cell);
  }
  return runs;
}

void create_vertices(MeshDb& db, const io::MeshData& data, swap::Coordinates* taken) {
  const GeomModel& model = db.model();
  for (std::size_t v = 0; v < data.vertex_class.size(); ++v) {
    const ModelIndex cls = model.at(data.vertex_class[v], "from_mesh_data");
    if (taken) {
      db.create_vertex_slot_in_place(cls);
    } else {
      db.create_vertex_slot(&data.xyz[3 * v], cls);
    }
  }
}

/// from_mesh_data, the coordinates copied from data.xyz or, given `taken` (data.xyz moved out),
/// taken over. The paper's order of creation: the listed (boundary, interface) facets first,
/// as the data orients them; then the cells, each interior facet made by its first cell on
/// its region, as create_cell_slot one cell at a time would make the same slots. Each cell's
/// facets are found by their run in the sort of the cell facets, not looked up; the facet
/// index is left lapsed, as the swap wants it (native_view_3d.hpp).
MeshDb build_database(const io::MeshData& data, swap::Coordinates* taken, io::CellFacetSort sort) {
  FacetRuns runs = facet_runs(data, sort.by_key);
  sort.by_key = {};  // its memory back before the database's grows
  MeshDb db(data.dim);
  db.model() = model_of(data);
  const GeomModel& model = db.model();
  const std::size_t cells = data.cell_count();
  if (taken) db.take_coordinates(std::move(*taken));
  db.let_facet_index_lapse();
  db.reserve(data.vertex_class.size(), runs.count, cells);
  create_vertices(db, data, taken);
  db.reserve_cells_at_vertices(data.cells);
  std::vector<std::uint32_t> run_facet(runs.count, MeshDb::kNone);
  const auto m = static_cast<std::size_t>(data.dim);
  for (std::size_t i = 0; i < data.facet_count(); ++i) {
    const auto [f, status] = db.create_facet_slot(&data.facets[m * i], model.at(data.facet_class[i], "from_mesh_data"));
    if (status == CreationStatus::created_new) run_facet[runs.of_listed[i]] = f;
  }
  db.let_facet_index_lapse();  // the listed facets' index: no cell looks a facet up
  const auto n = static_cast<std::size_t>(data.dim + 1);
  for (std::size_t c = 0; c < cells; ++c) {
    const ModelIndex region = model.at(data.cell_class[c], "from_mesh_data");
    db.create_cell_slot_by_runs(&data.cells[n * c], region, region, &runs.of_cell_facet[n * c], run_facet);
  }
  db.lower_elements() = data.lower;
  return db;
}

}  // namespace

MeshDb from_mesh_data(const io::MeshData& data) {
  return build_database(data, nullptr, {io::detail::cell_facets_by_key(data)});
}

MeshDb from_mesh_data(io::MeshData&& data) {
  io::CellFacetSort sort{io::detail::cell_facets_by_key(data)};  // before the points move: it counts them
  swap::Coordinates xyz = std::move(data.xyz);
  return build_database(data, &xyz, std::move(sort));
}

MeshDb from_mesh_data(const io::MeshData& data, io::CellFacetSort sort) { return build_database(data, nullptr, std::move(sort)); }

MeshDb from_mesh_data(io::MeshData&& data, io::CellFacetSort sort) {
  swap::Coordinates xyz = std::move(data.xyz);
  return build_database(data, &xyz, std::move(sort));
}

namespace {

io::MeshData flat_mesh(const MeshDb& db, bool borrow_points) {
  io::MeshData out;
  out.dim = db.dim();
  const GeomModel& model = db.model();
  out.model = model.entities();
  out.physicals = model.physicals();
  const std::uint32_t slots = db.vertex_slots().size();
  const bool dense = db.vertex_slots().live_count() == slots;
  if (borrow_points && dense) out.xyz = swap::Coordinates::borrowed(db.coordinates().first(3 * std::size_t{slots}));
  std::vector<std::uint32_t> renumber(slots, MeshDb::kNone);
  for (std::uint32_t v = 0; v < slots; ++v) {
    if (!db.vertex_slots().live(v)) continue;
    renumber[v] = static_cast<std::uint32_t>(out.vertex_class.size());
    if (!(borrow_points && dense)) {
      const double* p = db.vertex_xyz(v);
      out.xyz.insert(out.xyz.end(), p, p + 3);
    }
    out.vertex_class.push_back(model.entity(db.vertex_class(v)).ref);
  }
  const int n = db.dim() + 1;
  for (std::uint32_t c = 0; c < db.cell_slots().size(); ++c) {
    if (!db.cell_slots().live(c)) continue;
    for (int i = 0; i < n; ++i) out.cells.push_back(renumber[db.cell_vertices(c)[static_cast<std::size_t>(i)]]);
    out.cell_class.push_back(model.entity(db.cell_class(c)).ref);
  }
  for (std::uint32_t f = 0; f < db.facet_slots().size(); ++f) {
    if (!db.facet_slots().live(f) || db.facet_cells(f)[0] == MeshDb::kNone || !listed(db, f)) continue;
    for (int i = 0; i < db.dim(); ++i) out.facets.push_back(renumber[db.facet_vertices(f)[static_cast<std::size_t>(i)]]);
    out.facet_class.push_back(model.entity(db.facet_class(f)).ref);
  }
  out.lower = db.lower_elements();
  for (io::LowerElements& group : out.lower) {
    for (std::uint32_t& v : group.vertices) v = renumber[v];
  }
  return out;
}

}  // namespace

io::MeshData to_mesh_data(const MeshDb& db) { return flat_mesh(db, false); }

io::MeshData to_mesh_data_borrowing_points(const MeshDb& db) { return flat_mesh(db, true); }

}  // namespace meshswap::db
