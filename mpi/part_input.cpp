#include "part_input.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <system_error>

#include "collective_step.hpp"
#include "geometry/predicates.hpp"
#include "io/mesh_file_error.hpp"
#include "io/msh_parts.hpp"
#include "io/sorted_tags.hpp"
#include "io/validate_mesh_data.hpp"
#include "mesh_rest.hpp"
#include "mpi_comm.hpp"

namespace meshswap::mpi {
namespace {

constexpr const char* kProgram = "meshswap-mpi";
constexpr std::uint64_t kIdLimit = std::uint64_t{1} << 40;  // distributed_rounds names new cells from there

struct NodeRecord {
  std::uint64_t tag;
  std::array<double, 3> xyz;
  io::ModelRef entity;
};
static_assert(sizeof(NodeRecord) == 40);

// A facet, line or point: its tag, dimension, node tags (dim + 1 of them) and class.
struct ElementRecord {
  std::uint64_t tag;
  std::array<std::uint64_t, 3> nodes;
  io::ModelRef entity;
  std::int32_t dim;
  std::int32_t unused = 0;
};
static_assert(sizeof(ElementRecord) == 48);

// This rank's cells as its parts give them: node tags, and the part each came from.
struct PartCells {
  std::vector<std::uint64_t> tags;
  std::vector<std::uint64_t> nodes;  // 4 per cell
  std::vector<io::ModelRef> classes;
  std::vector<std::uint32_t> part;   // 1-based
};

void read_my_parts(const std::filesystem::path& whole, std::size_t parts, int rank, int ranks, std::vector<io::MshPart>& mine) {
  for (std::size_t k = static_cast<std::size_t>(rank) + 1 + (rank == 0 ? ranks : 0); k <= parts;
       k += static_cast<std::size_t>(ranks)) {
    const auto file = io::part_file(whole, k);
    mine.push_back(io::read_msh_part(file));
    if (mine.back().parts != parts)
      throw io::MeshFileError(file, "it is a part of a mesh of " + std::to_string(mine.back().parts) + " parts, and " +
                                        io::part_file(whole, 1).filename().string() + " of one of " + std::to_string(parts));
  }
}

// This rank's parts as records for rank 0 (nodes, the boundary) and its cells; the parts are
// emptied on the way.
void take_records(std::vector<io::MshPart>& mine, int rank, int ranks, std::vector<NodeRecord>& nodes,
                  std::vector<ElementRecord>& elements, PartCells& cells) {
  for (std::size_t i = 0; i < mine.size(); ++i) {
    io::MshPart& p = mine[i];
    for (std::size_t n = 0; n < p.node_tags.size(); ++n)
      nodes.push_back({p.node_tags[n], {p.xyz[3 * n], p.xyz[3 * n + 1], p.xyz[3 * n + 2]}, p.node_class[n]});
    const auto add = [&](const io::PartElements& e, int dim) {
      const auto per = static_cast<std::size_t>(dim + 1);
      for (std::size_t k = 0; k < e.tags.size(); ++k) {
        ElementRecord r{e.tags[k], {}, e.classes[k], dim};
        for (std::size_t j = 0; j < per; ++j) r.nodes[j] = e.nodes[per * k + j];
        elements.push_back(r);
      }
    };
    add(p.facets, 2);
    for (std::size_t d = 0; d < p.lower.size(); ++d) add(p.lower[d], static_cast<int>(d));
    const auto part = static_cast<std::uint32_t>(static_cast<std::size_t>(rank) + 1 + i * static_cast<std::size_t>(ranks));
    cells.tags.insert(cells.tags.end(), p.cells.tags.begin(), p.cells.tags.end());
    cells.nodes.insert(cells.nodes.end(), p.cells.nodes.begin(), p.cells.nodes.end());
    cells.classes.insert(cells.classes.end(), p.cells.classes.begin(), p.cells.classes.end());
    cells.part.insert(cells.part.end(), p.cells.tags.size(), part);
    if (i > 0 || rank != 0) p = io::MshPart{};  // rank 0 keeps its first part's model
  }
}

// Rank 0: the vertices by rising node tag, each once; a node in several parts must have one
// position there, and is classified on the lowest-dimensional entity any part gives it.
std::vector<std::uint64_t> number_vertices(std::vector<NodeRecord>& nodes, io::MeshData& rest,
                                           const std::filesystem::path& whole) {
  std::sort(nodes.begin(), nodes.end(),
            [](const NodeRecord& a, const NodeRecord& b) { return std::tie(a.tag, a.entity) < std::tie(b.tag, b.entity); });
  std::vector<std::uint64_t> tags;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (i > 0 && nodes[i].tag == nodes[i - 1].tag) {
      if (nodes[i].xyz != nodes[i - 1].xyz)
        throw io::MeshFileError(whole, "node " + std::to_string(nodes[i].tag) + " has different positions in two parts");
      continue;
    }
    tags.push_back(nodes[i].tag);
    rest.xyz.insert(rest.xyz.end(), nodes[i].xyz.begin(), nodes[i].xyz.end());
    rest.vertex_class.push_back(nodes[i].entity);
  }
  io::check_coordinates(rest.xyz, 3, whole, [&](std::size_t v) { return "node " + std::to_string(tags[v]); });
  return tags;
}

// The vertices' node tags, rising: a tag's place is its vertex number.
using NodeNumbers = io::detail::SortedTags<std::uint64_t>;

NodeNumbers node_numbers(const std::vector<std::uint64_t>& tags) {
  NodeNumbers numbers;
  numbers.reserve(tags.size());
  for (const std::uint64_t t : tags) numbers.push_back(t);
  numbers.seal();
  return numbers;
}

// A node tag's vertex number; an error of file() (made only then) if no part defines it.
template <class FileOf>
std::uint32_t vertex_of(const NodeNumbers& numbers, std::uint64_t node, std::uint64_t element, const FileOf& file) {
  if (const auto place = numbers.place(node)) return static_cast<std::uint32_t>(*place);
  throw io::MeshFileError(file(), "element " + std::to_string(element) + " names node " + std::to_string(node) +
                                      ", which no part defines");
}

// Rank 0: the facets and lower elements by rising element tag, each once (an element on a
// seam is in the files of the parts on either side).
void add_elements(std::vector<ElementRecord>& elements, const NodeNumbers& numbers, io::MeshData& rest,
                  const std::filesystem::path& whole) {
  const auto file = [&] { return whole; };
  std::sort(elements.begin(), elements.end(), [](const ElementRecord& a, const ElementRecord& b) { return a.tag < b.tag; });
  std::array<io::LowerElements, 2> lower{io::LowerElements{0, {}, {}}, io::LowerElements{1, {}, {}}};
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const ElementRecord& e = elements[i];
    if (i > 0 && e.tag == elements[i - 1].tag) {
      const ElementRecord& before = elements[i - 1];
      if (e.dim != before.dim || e.nodes != before.nodes || e.entity != before.entity)
        throw io::MeshFileError(whole, "element " + std::to_string(e.tag) + " differs between two parts");
      continue;
    }
    std::vector<std::uint32_t>& into = e.dim == 2 ? rest.facets : lower[static_cast<std::size_t>(e.dim)].vertices;
    for (int j = 0; j <= e.dim; ++j) into.push_back(vertex_of(numbers, e.nodes[static_cast<std::size_t>(j)], e.tag, file));
    (e.dim == 2 ? rest.facet_class : lower[static_cast<std::size_t>(e.dim)].classes).push_back(e.entity);
  }
  for (io::LowerElements& l : lower)
    if (!l.classes.empty()) rest.lower.push_back(std::move(l));
}

// This rank's cells by rest's vertex numbers, each positively oriented (an inverted one
// flipped, as a single file's read does); a flat cell is an error of its part file.
std::size_t number_cells(const PartCells& in, const NodeNumbers& numbers, const std::filesystem::path& whole,
                         RankMesh& mesh) {
  std::size_t flipped = 0;
  const std::size_t n = in.tags.size();
  mesh.cells.resize(4 * n);
  mesh.classes = in.classes;
  mesh.ids = in.tags;
  for (std::size_t c = 0; c < n; ++c) {
    const auto file = [&] { return io::part_file(whole, in.part[c]); };
    if (in.tags[c] >= kIdLimit)
      throw io::MeshFileError(file(), "element tag " + std::to_string(in.tags[c]) + " is too large (2^40 and over)");
    std::uint32_t* v = &mesh.cells[4 * c];
    for (std::size_t j = 0; j < 4; ++j) v[j] = vertex_of(numbers, in.nodes[4 * c + j], in.tags[c], file);
    auto p = [&](std::size_t j) { return &mesh.rest.xyz[3 * std::size_t{v[j]}]; };
    const int o = geom::orient3d(p(0), p(1), p(2), p(3));
    if (o == 0)
      throw io::MeshFileError(file(), "cell " + std::to_string(in.tags[c]) + " (element tag) is flat (zero volume)");
    if (o < 0) std::swap(v[2], v[3]), ++flipped;
  }
  return flipped;
}

}  // namespace

bool names_partitioned_mesh(const std::filesystem::path& in) {
  std::error_code error;
  return !std::filesystem::exists(in, error) && std::filesystem::exists(io::part_file(in, 1), error);
}

int read_partitioned_mesh(MPI_Comm comm, const std::filesystem::path& whole, RankMesh& mesh) {
  const int rank = rank_of(comm), ranks = size_of(comm);
  std::vector<io::MshPart> mine;
  if (int code = collectively(comm, kProgram, [&] {
        if (rank == 0) mine.push_back(io::read_msh_part(io::part_file(whole, 1)));
      }))
    return code;
  std::uint64_t parts = rank == 0 ? mine.front().parts : 0;
  broadcast_bytes(&parts, sizeof parts, 0, comm);
  mesh.parts = parts;
  if (int code = collectively(comm, kProgram, [&] { read_my_parts(whole, parts, rank, ranks, mine); })) return code;

  std::vector<NodeRecord> nodes;
  std::vector<ElementRecord> elements;
  PartCells cells;
  take_records(mine, rank, ranks, nodes, elements, cells);
  nodes = gather_to(nodes, 0, comm);
  elements = gather_to(elements, 0, comm);
  std::vector<std::uint64_t> tags;
  if (int code = collectively(comm, kProgram, [&] {
        if (rank != 0) return;
        mesh.rest.dim = 3;
        mesh.rest.model = std::move(mine.front().model);
        mesh.rest.physicals = std::move(mine.front().physicals);
        mine.clear();
        tags = number_vertices(nodes, mesh.rest, whole);
        add_elements(elements, node_numbers(tags), mesh.rest, whole);
      }))
    return code;
  nodes = {};
  elements = {};
  broadcast_mesh_rest(mesh.rest, 0, comm);
  broadcast(tags, 0, comm);
  const NodeNumbers numbers = node_numbers(tags);
  tags = {};
  const std::uint64_t cell_count = all_reduce<std::uint64_t>(cells.tags.size(), MPI_SUM, comm);
  std::size_t flipped = 0;
  if (int code = collectively(comm, kProgram, [&] {
        if (cell_count == 0 && rank == 0)
          throw io::MeshFileError(whole, "no part holds a tetrahedron (meshswap-mpi swaps tetrahedral meshes)");
        flipped = number_cells(cells, numbers, whole, mesh);
      }))
    return code;
  mesh.reoriented = all_reduce<std::uint64_t>(flipped, MPI_SUM, comm);
  return cli::kOk;
}

}  // namespace meshswap::mpi
