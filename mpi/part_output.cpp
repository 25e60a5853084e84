#include "part_output.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <optional>

#include "collective_step.hpp"
#include "cell_faces.hpp"
#include "io/msh_parts.hpp"
#include "mpi_comm.hpp"
#include "support/vertex_tuple_order.hpp"

namespace meshswap::mpi {
namespace {

using Key = FaceKey;

struct FacetCandidate {
  Key key;       // rising
  Key outward;   // as the cell's outward face
  std::int32_t model;
  std::int32_t rank;
};
static_assert(sizeof(FacetCandidate) == 32);

std::vector<FacetCandidate> candidates_of(const swap::TetSoup& part, int rank) {
  std::vector<FacetCandidate> out;
  for (std::size_t c = 0; c < part.cell_count(); ++c)
    for (int i = 0; i < 4; ++i) {
      const std::int32_t model = part.face_models[c][static_cast<std::size_t>(i)];
      if (part.model_dims[static_cast<std::size_t>(model)] != 2) continue;
      const Key outward = outward_face(part.cells[c], i);
      out.push_back({swap::rising<3>(outward), outward, model, rank});
    }
  return out;
}

// Rank 0: each face once (from the lowest rank: the gather is in rank order, the sort
// stable); the listed ones first, in rest's order and orientation, then the new ones.
SoupFacets order_facets(std::vector<FacetCandidate> all, const io::MeshData& rest, const std::vector<io::ModelRef>& models) {
  std::stable_sort(all.begin(), all.end(), [](const FacetCandidate& a, const FacetCandidate& b) { return a.key < b.key; });
  all.erase(std::unique(all.begin(), all.end(), [](const FacetCandidate& a, const FacetCandidate& b) { return a.key == b.key; }),
            all.end());
  std::vector<std::pair<Key, std::size_t>> listed(rest.facet_count());
  for (std::size_t k = 0; k < listed.size(); ++k)
    listed[k] = {swap::rising<3>({rest.facets[3 * k], rest.facets[3 * k + 1], rest.facets[3 * k + 2]}), k};
  std::sort(listed.begin(), listed.end());
  std::vector<std::size_t> kept_as(rest.facet_count(), all.size());  // listed facet -> candidate
  std::vector<const FacetCandidate*> fresh;
  for (const FacetCandidate& f : all) {
    const auto it = std::lower_bound(listed.begin(), listed.end(), std::pair(f.key, std::size_t{0}));
    if (it != listed.end() && it->first == f.key) kept_as[it->second] = static_cast<std::size_t>(&f - all.data());
    else fresh.push_back(&f);
  }
  SoupFacets out;
  const auto add = [&](const Key& vertices, const FacetCandidate& f) {
    out.vertices.insert(out.vertices.end(), vertices.begin(), vertices.end());
    out.classes.push_back(models.at(static_cast<std::size_t>(f.model)));
    out.owner.push_back(f.rank);
  };
  for (std::size_t k = 0; k < kept_as.size(); ++k)
    if (kept_as[k] < all.size()) add({rest.facets[3 * k], rest.facets[3 * k + 1], rest.facets[3 * k + 2]}, all[kept_as[k]]);
  for (const FacetCandidate* f : fresh) add(f->outward, *f);
  return out;
}

// The part's vertices: those of its cells, and on rank 0 those of no rank's cells; `list`
// rising (the whole mesh's numbers), `local_of` each whole-mesh vertex's place in it (kNone:
// not in the part).
struct PartVertices {
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  std::vector<std::uint32_t> list;
  std::vector<std::uint32_t> local_of;
  bool holds(std::uint32_t v) const { return local_of[v] != kNone; }
};

PartVertices part_vertices(MPI_Comm comm, const swap::TetSoup& part, std::size_t vertex_count) {
  std::vector<std::uint8_t> used(vertex_count, 0);
  for (const auto& cell : part.cells)
    for (const std::uint32_t v : cell) used[v] = 1;
  std::vector<std::uint8_t> anyone = used;
  all_reduce(anyone, MPI_MAX, comm);
  const bool root = rank_of(comm) == 0;
  PartVertices vertices{{}, std::vector<std::uint32_t>(vertex_count, PartVertices::kNone)};
  for (std::size_t v = 0; v < vertex_count; ++v)
    if (used[v] || (root && !anyone[v])) {
      vertices.local_of[v] = static_cast<std::uint32_t>(vertices.list.size());
      vertices.list.push_back(static_cast<std::uint32_t>(v));
    }
  return vertices;
}

// Each lower element's writer: the lowest rank whose part holds all its vertices (rank 0 if
// none does).
std::vector<std::vector<std::int32_t>> lower_owners(MPI_Comm comm, const io::MeshData& rest,
                                                    const PartVertices& vertices) {
  const std::int32_t me = rank_of(comm), ranks = size_of(comm);
  std::vector<std::vector<std::int32_t>> owners;
  for (const io::LowerElements& l : rest.lower) {
    const auto per = static_cast<std::size_t>(l.dim + 1);
    std::vector<std::int32_t> owner(l.classes.size(), ranks);
    for (std::size_t e = 0; e < owner.size(); ++e) {
      bool holds = true;
      for (std::size_t j = 0; j < per; ++j) holds = holds && vertices.holds(l.vertices[per * e + j]);
      if (holds) owner[e] = me;
    }
    all_reduce(owner, MPI_MIN, comm);
    for (std::int32_t& o : owner) o = o == ranks ? 0 : o;
    owners.push_back(std::move(owner));
  }
  return owners;
}

// The part as a MeshData of its own vertices: cells in the rising order of their vertex
// tuples, or of their ids where they are to be tagged by them.
io::MeshData part_mesh(const io::MeshData& rest, const swap::TetSoup& part, const std::vector<io::ModelRef>& models,
                       const PartVertices& vertices, const SoupFacets& facets,
                       const std::vector<std::vector<std::int32_t>>& lower_owner, std::int32_t me,
                       const std::optional<std::uint64_t>& tags_from_ids, io::PartNumbering& tags) {
  const auto local = [&](std::uint32_t v) { return vertices.local_of[v]; };
  io::MeshData m;
  m.dim = 3;
  for (const std::uint32_t v : vertices.list) {
    m.xyz.insert(m.xyz.end(), rest.xyz.begin() + 3 * std::ptrdiff_t{v}, rest.xyz.begin() + 3 * std::ptrdiff_t{v} + 3);
    m.vertex_class.push_back(rest.vertex_class[v]);
  }
  std::vector<std::size_t> order(part.cell_count());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (tags_from_ids) {
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return part.ids[a] < part.ids[b]; });
    for (const std::size_t c : order) tags.cell_tags.push_back(part.ids[c] + *tags_from_ids);
  } else {
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return swap::rising<4>(part.cells[a]) < swap::rising<4>(part.cells[b]); });
  }
  for (const std::size_t c : order) {
    for (const std::uint32_t v : part.cells[c]) m.cells.push_back(local(v));
    m.cell_class.push_back(models.at(static_cast<std::size_t>(part.regions[c])));
  }
  for (std::size_t f = 0; f < facets.owner.size(); ++f)
    if (facets.owner[f] == me) {
      for (std::size_t j = 0; j < 3; ++j) m.facets.push_back(local(facets.vertices[3 * f + j]));
      m.facet_class.push_back(facets.classes[f]);
      tags.facet_tags.push_back(f);  // its place among every facet, for now
    }
  for (std::size_t s = 0; s < rest.lower.size(); ++s) {
    const io::LowerElements& l = rest.lower[s];
    const auto per = static_cast<std::size_t>(l.dim + 1);
    io::LowerElements mine{l.dim, {}, {}};
    tags.lower_tags.emplace_back();
    for (std::size_t e = 0; e < l.classes.size(); ++e)
      if (lower_owner[s][e] == me) {
        for (std::size_t j = 0; j < per; ++j) mine.vertices.push_back(local(l.vertices[per * e + j]));
        mine.classes.push_back(l.classes[e]);
        tags.lower_tags.back().push_back(e);  // its place among the set's, for now
      }
    m.lower.push_back(std::move(mine));
  }
  m.model = rest.model;
  m.physicals = rest.physicals;
  return m;
}

// The whole mesh's tags: the vertices' numbers + 1; the cells' own tags, or runs of the parts
// in rank order (1 ... the cell count); then every facet by its place in the whole list, then
// each kind of lower element by its place in rest's.
void number_part(MPI_Comm comm, const io::MeshData& rest, const SoupFacets& facets, const PartVertices& vertices,
                 std::size_t cells, io::PartNumbering& n) {
  n.part = static_cast<std::size_t>(rank_of(comm)) + 1;
  n.parts = static_cast<std::size_t>(size_of(comm));
  for (const std::uint32_t v : vertices.list) n.node_tags.push_back(std::size_t{v} + 1);
  std::uint64_t last_cell_tag = 0;
  if (n.cell_tags.empty()) {
    const std::uint64_t first = sum_below(cells, comm) + 1;
    for (std::size_t c = 0; c < cells; ++c) n.cell_tags.push_back(first + c);
    last_cell_tag = all_reduce<std::uint64_t>(cells, MPI_SUM, comm);
  } else {
    last_cell_tag = all_reduce<std::uint64_t>(n.cell_tags.back(), MPI_MAX, comm);
  }
  std::size_t base = last_cell_tag + 1;
  for (std::size_t& t : n.facet_tags) t += base;
  base += facets.owner.size();
  for (std::size_t s = 0; s < n.lower_tags.size(); ++s) {
    for (std::size_t& t : n.lower_tags[s]) t += base;
    base += rest.lower[s].classes.size();
  }
}

}  // namespace

SoupFacets facets_of_soup(MPI_Comm comm, const io::MeshData& rest, const swap::TetSoup& part,
                          const std::vector<io::ModelRef>& models) {
  std::vector<FacetCandidate> all = gather_to(candidates_of(part, rank_of(comm)), 0, comm);
  SoupFacets facets;
  if (rank_of(comm) == 0) facets = order_facets(std::move(all), rest, models);
  broadcast(facets.vertices, 0, comm);
  broadcast(facets.classes, 0, comm);
  broadcast(facets.owner, 0, comm);
  return facets;
}

int write_partitioned_mesh(MPI_Comm comm, const std::filesystem::path& whole, const io::MeshData& rest,
                           const swap::TetSoup& part, const std::vector<io::ModelRef>& models, const SoupFacets& facets,
                           std::optional<std::uint64_t> tags_from_ids) {
  const std::int32_t me = rank_of(comm);
  const PartVertices vertices = part_vertices(comm, part, rest.vertex_count());
  const auto owners = lower_owners(comm, rest, vertices);
  io::PartNumbering numbering;
  const io::MeshData m = part_mesh(rest, part, models, vertices, facets, owners, me, tags_from_ids, numbering);
  number_part(comm, rest, facets, vertices, m.cell_count(), numbering);
  std::optional<io::StagedMeshFile> staged;
  const auto file = io::part_file(whole, numbering.part);
  if (int code = collectively(comm, "meshswap-mpi", [&] { staged.emplace(io::stage_msh_part(m, numbering, file)); })) return code;
  return collectively(comm, "meshswap-mpi", [&] { staged->commit(); });
}

}  // namespace meshswap::mpi
