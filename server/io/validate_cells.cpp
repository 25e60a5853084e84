// check_cells, check_facet_sharing, check_listed_facets.
#include <algorithm>
#include <array>
#include <optional>
#include <utility>
#include <span>
#include <string>
#include <vector>

#include "io/cell_facets.hpp"
#include "io/cell_geometry.hpp"
#include "io/key_order.hpp"
#include "io/key_runs.hpp"
#include "io/mesh_file_error.hpp"
#include "io/text_format.hpp"
#include "io/validate_steps.hpp"

namespace meshswap::io::detail {
namespace {

std::span<const std::uint32_t> cell_span(const MeshData& mesh, std::size_t c) {
  const auto stride = static_cast<std::size_t>(mesh.dim + 1);
  return std::span(mesh.cells).subspan(c * stride, stride);
}

std::string describe_cell(const MeshData& mesh, std::size_t c) {
  return "cell " + std::to_string(c) + " (vertices " + join_indices(cell_span(mesh, c)) + ")";
}

void check_orientations(const MeshData& mesh, const std::filesystem::path& file) {
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const int o = cell_orientation(mesh, c);
    if (o == 0)
      throw MeshFileError(file, describe_cell(mesh, c) + " is flat (zero " +
                                    (mesh.dim == 3 ? "volume)" : "area)"));
    if (o < 0)
      throw MeshFileError(file, describe_cell(mesh, c) + " is inverted (negative " +
                                    (mesh.dim == 3 ? "volume)" : "area)"));
  }
}

/// A cell's vertices in increasing order (2D: the last one kNoVertex).
std::array<std::uint32_t, 4> sorted_vertices(const MeshData& mesh, std::size_t c) {
  std::array<std::uint32_t, 4> v{kNoVertex, kNoVertex, kNoVertex, kNoVertex};
  std::ranges::copy(cell_span(mesh, c), v.begin());
  std::sort(v.begin(), v.end());
  return v;
}

// Two cells on one vertex set share every facet, so each such pair lies in a run of
// cell_facets of one key: the runs are searched (linear: a run holds two cells in any mesh
// fit to read), not every cell sorted. Reported: the least vertex set held twice and its two
// least cells, as a sort of all cells by (vertices, cell) finds them.
void check_duplicates(const MeshData& mesh, const CellFacets& cf, const std::filesystem::path& file) {
  struct Sorted {
    std::array<std::uint32_t, 4> v;
    std::size_t cell;
    auto operator<=>(const Sorted&) const = default;
  };
  std::optional<std::pair<Sorted, std::size_t>> least;  // (vertex set and first cell, second cell)
  std::vector<Sorted> run;
  for_each_key_run(cf, [&](std::size_t first, std::size_t last) {
    if (last - first < 2) return;
    run.clear();
    for (std::size_t i = first; i < last; ++i) run.push_back({sorted_vertices(mesh, cf[i].cell()), cf[i].cell()});
    std::sort(run.begin(), run.end());
    for (std::size_t i = 1; i < run.size(); ++i)
      if (run[i].v == run[i - 1].v && (!least || run[i - 1] < least->first)) least = {{run[i - 1], run[i].cell}};
  });
  if (!least) return;
  throw MeshFileError(file, "cells " + std::to_string(least->first.cell) + " and " + std::to_string(least->second) +
                                " are duplicates (same vertices " + join_indices(cell_span(mesh, least->second)) + ")");
}

template <class Sorted>
bool contains_key(const Sorted& sorted, const FacetKey& key) {
  return first_of_key(sorted, key) != sorted.end();
}

void check_listed_are_faces(const MeshData& mesh, const std::vector<ListedFacet>& listed,
                            const CellFacets& cf, const std::filesystem::path& file) {
  for (std::size_t i = 0; i < listed.size(); ++i) {
    const auto& l = listed[i];
    if (i > 0 && same_key(listed[i - 1].key, l.key))
      throw MeshFileError(file, "facet " + describe_key(l.key, mesh.dim) + " is listed twice (facets " +
                                    std::to_string(listed[i - 1].facet) + " and " +
                                    std::to_string(l.facet) + ")");
    if (!contains_key(cf, l.key))
      throw MeshFileError(file, "facet " + std::to_string(l.facet) + " " + describe_key(l.key, mesh.dim) +
                                    " is not a face of any cell");
  }
}

}  // namespace

void check_cells(const MeshData& mesh, const CellFacets& cell_facets, const std::filesystem::path& file) {
  check_orientations(mesh, file);
  check_duplicates(mesh, cell_facets, file);
}

std::size_t check_facet_sharing(const CellFacets& cf, int dim, const std::filesystem::path& file) {
  std::size_t facets = 0;
  for_each_key_run(cf, [&](std::size_t first, std::size_t last) {
    ++facets;
    if (last - first <= 2) return;
    std::string cells;
    for (std::size_t i = first; i < last; ++i) cells += (i > first ? ", " : "") + std::to_string(cf[i].cell());
    throw MeshFileError(file, "facet " + describe_key(cf[first].key, dim) + " is on " +
                                  std::to_string(last - first) + " cells (" + cells +
                                  "); at most two cells may share a facet");
  });
  return facets;
}

void check_listed_facets(const MeshData& mesh, const CellFacets& cf, const std::filesystem::path& file) {
  const auto listed = listed_facets_by_key(mesh);
  check_listed_are_faces(mesh, listed, cf, file);
  for_each_key_run(cf, [&](std::size_t first, std::size_t last) {
    const bool boundary = last - first == 1;
    const bool interface = last - first == 2 && mesh.cell_class[cf[first].cell()] != mesh.cell_class[cf[first + 1].cell()];
    if ((!boundary && !interface) || contains_key(listed, cf[first].key)) return;
    throw MeshFileError(file, std::string(boundary ? "boundary" : "interface") + " facet " +
                                  describe_key(cf[first].key, mesh.dim) + " of cell " +
                                  std::to_string(cf[first].cell()) +
                                  " is not listed: a mesh with facets must list (classify) every "
                                  "boundary and interface facet (gmsh: save all elements, "
                                  "Mesh.SaveAll = 1)");
  });
}

}  // namespace meshswap::io::detail
