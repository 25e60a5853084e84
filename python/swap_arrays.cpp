#include "swap_arrays.hpp"

#include <set>
#include <utility>

#include "db/convert.hpp"
#include "io/mesh_io.hpp"
#include "mesh_stats.hpp"
#include "swap_report.hpp"
#include "swap_run.hpp"

namespace meshswap::python {
namespace {

constexpr const char* kLabel = "arrays";

/// The arrays as a file reader would give them: cells on their regions, every vertex on the
/// first region until the classification is inferred.
io::MeshData mesh_data(int dim, swap::Coordinates xyz, std::span<const std::int64_t> cells,
                       std::span<const std::int64_t> regions) {
  io::MeshData m;
  m.dim = dim;
  m.xyz = std::move(xyz);
  const std::size_t n = m.vertex_count();
  const auto per = static_cast<std::size_t>(dim + 1);
  m.cells.reserve(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i] < 0 || static_cast<std::uint64_t>(cells[i]) >= n)
      throw io::MeshFileError(kLabel, "cell " + std::to_string(i / per) + " names vertex " + std::to_string(cells[i]) +
                                          ", but there are only " + std::to_string(n) + " vertices");
    m.cells.push_back(static_cast<std::uint32_t>(cells[i]));
  }
  std::set<int> tags;
  for (std::size_t c = 0; c < cells.size() / per; ++c) {
    const std::int64_t t = regions.empty() ? 1 : regions[c];
    if (t < 1 || t > INT32_MAX)
      throw io::MeshFileError(kLabel, "cell " + std::to_string(c) + " has the region " + std::to_string(t) +
                                          " (a region is an integer from 1 to 2147483647)");
    m.cell_class.push_back({dim, static_cast<int>(t)});
    tags.insert(static_cast<int>(t));
  }
  for (const int t : tags) m.model.push_back({{dim, t}, "", {}});
  m.vertex_class.assign(n, {dim, tags.empty() ? 1 : *tags.begin()});
  return m;
}

cli::SwapPlan plan_of(const ArraySwapOptions& o) {
  cli::SwapPlan plan;
  plan.criteria = o.criteria;
  plan.user = o.user;
  plan.recursion = o.recursion;
  plan.edge_swapping = o.edge_swapping;
  plan.boundary_mutable = o.boundary_mutable;
  plan.max_edge_ring = o.max_edge_ring;
  plan.attack_worst = o.attack;
  plan.only_worse_than_deg = o.only_worse_than_deg;
  plan.time_limit_seconds = o.time_limit_seconds;
  plan.threads = o.threads;
  if (o.patch_cells > 0) plan.cells_per_patch = o.patch_cells;
  return plan;
}

}  // namespace

ArraySwapResult swap_arrays(int dim, swap::Coordinates xyz, std::span<const std::int64_t> cells,
                            std::span<const std::int64_t> regions, const ArraySwapOptions& options) {
  const auto per = static_cast<std::size_t>(dim + 1);
  if (dim != 2 && dim != 3) throw io::MeshFileError(kLabel, "cells of " + std::to_string(per) + " points (3: triangles, 4: tets)");
  if (cells.size() % per != 0 || xyz.size() % 3 != 0) throw io::MeshFileError(kLabel, "arrays of the wrong shape");
  if (!regions.empty() && regions.size() != cells.size() / per)
    throw io::MeshFileError(kLabel, std::to_string(regions.size()) + " regions for " + std::to_string(cells.size() / per) + " cells");
  const double* lent = xyz.is_borrowed() ? xyz.data() : nullptr;
  io::ReadReport read;
  io::CellFacetSort sort;
  io::MeshData checked = io::checked_mesh(mesh_data(dim, std::move(xyz), cells, regions), kLabel, &read, {.sort = &sort});
  const cli::MeshStats before = cli::compute_stats(checked, read.faces, options.statistics);
  db::MeshDb db = db::from_mesh_data(std::move(checked), std::move(sort));  // the points taken over
  const auto poll = options.poll;
  const cli::SwapRun run = cli::run_swaps(db, plan_of(options), [poll](swap::Criterion, std::size_t, std::size_t) {
    if (poll) poll();
  });
  const io::MeshData swapped = db::to_mesh_data_borrowing_points(db);
  const cli::MeshStats after = cli::compute_stats(db, swapped, options.statistics);
  ArraySwapResult out;
  out.cells.assign(swapped.cells.begin(), swapped.cells.end());
  for (const auto& r : swapped.cell_class) out.regions.push_back(r.tag);
  out.report_json = cli::swap_report_json(before, after, run, "native", "", "ours");
  out.reoriented_cells = read.reoriented_cells;
  out.points_read_in_place = lent != nullptr && db.coordinates().data() == lent && swapped.xyz.data() == lent;
  return out;
}

}  // namespace meshswap::python
