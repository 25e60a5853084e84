// stage_msh_part: one part file of a partitioned .msh 4.1 mesh (msh_parts.hpp).
//   $MeshFormat $PhysicalNames $Entities   as a whole mesh's file (write_msh_entities.cpp)
//   $PartitionedEntities                   one piece per model entity the part touches
//   $Nodes, $Elements                      blocks by piece (and element type), the whole
//                                          mesh's tags (PartNumbering)
#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <stdexcept>

#include "io/mesh_file_error.hpp"
#include "io/msh_parts.hpp"
#include "io/output_file.hpp"
#include "io/writers.hpp"

namespace meshswap::io {
namespace {
using namespace detail;

/// A piece of a model entity in this part: its tag, and the entity's box in the part and
/// physical groups.
struct Piece {
  int tag = 0;
  EntityInfo info;
};

/// The pieces of the model entities this part's vertices and elements are on, by entity.
std::map<ModelRef, Piece> pieces_of(const MeshData& mesh, const PartNumbering& numbering) {
  std::array<int, 4> max_tag{};
  std::array<std::size_t, 4> count{};
  std::map<ModelRef, std::size_t> index_in_dim;
  for (const ModelEntity& e : mesh.model) {
    const auto d = static_cast<std::size_t>(e.ref.dim);
    max_tag[d] = std::max(max_tag[d], e.ref.tag);
    index_in_dim[e.ref] = count[d]++;
  }
  std::map<ModelRef, Piece> pieces;
  for (auto& [ref, info] : entity_infos(mesh)) {
    if (info.empty()) continue;  // nothing of it in this part
    const auto d = static_cast<std::size_t>(ref.dim);
    const std::size_t tag = static_cast<std::size_t>(max_tag[d]) + index_in_dim.at(ref) * numbering.parts + numbering.part;
    pieces[ref] = Piece{static_cast<int>(tag), std::move(info)};
  }
  return pieces;
}

void put_count(OutputFile& out, std::size_t n) { out.put(static_cast<std::int64_t>(n)); }

void write_pieces(const std::map<ModelRef, Piece>& pieces, const PartNumbering& numbering, OutputFile& out) {
  std::array<std::size_t, 4> counts{};
  for (const auto& [ref, p] : pieces) ++counts[static_cast<std::size_t>(ref.dim)];
  out.put("$PartitionedEntities\n");
  put_count(out, numbering.parts);
  out.put("\n0\n");
  for (std::size_t d = 0; d < 4; ++d) put_count(out, counts[d]), out.put(d < 3 ? " " : "\n");
  for (const auto& [ref, p] : pieces) {  // by (dim, tag): points, curves, surfaces, volumes
    out.put(static_cast<std::int64_t>(p.tag)).put(" ").put(static_cast<std::int64_t>(ref.dim)).put(" ")
        .put(static_cast<std::int64_t>(ref.tag)).put(" 1 ");
    put_count(out, numbering.part);
    const int coordinates = ref.dim == 0 ? 3 : 6;
    for (int k = 0; k < coordinates; ++k)
      out.put(" ").put_double(k < 3 ? p.info.lo[static_cast<std::size_t>(k)] : p.info.hi[static_cast<std::size_t>(k - 3)]);
    out.put(" ");
    put_count(out, p.info.physicals.size());
    for (const int g : p.info.physicals) out.put(" ").put(static_cast<std::int64_t>(g));
    out.put(ref.dim == 0 ? "\n" : " 0\n");
  }
  out.put("$EndPartitionedEntities\n");
}

void write_nodes(const MeshData& mesh, const std::map<ModelRef, Piece>& pieces, const PartNumbering& numbering,
                 OutputFile& out) {
  if (mesh.vertex_count() == 0) return;  // an empty part (gmsh takes no empty $Nodes)
  std::map<ModelRef, std::vector<std::size_t>> blocks;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) blocks[mesh.vertex_class[v]].push_back(v);
  const auto [lowest, highest] = std::minmax_element(numbering.node_tags.begin(), numbering.node_tags.end());
  out.put("$Nodes\n");
  put_count(out, blocks.size()), out.put(" "), put_count(out, mesh.vertex_count()), out.put(" ");
  put_count(out, *lowest), out.put(" "), put_count(out, *highest);
  out.put("\n");
  MshWords words(out, false);
  for (const auto& [ref, vertices] : blocks)
    put_node_block(words, mesh, {ref.dim, pieces.at(ref).tag}, vertices, [&](std::size_t v) { return numbering.node_tags[v]; });
  out.put("$EndNodes\n");
}

struct Element {
  std::size_t tag;
  const ElementSet* set;
  std::size_t index;
};

void write_elements(const MeshData& mesh, const std::map<ModelRef, Piece>& pieces, const PartNumbering& numbering,
                    OutputFile& out) {
  const auto sets = element_sets(mesh);
  std::map<std::pair<ModelRef, int>, std::vector<Element>> blocks;
  std::size_t count = 0, lowest = std::numeric_limits<std::size_t>::max(), highest = 0;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const auto& tags = s == 0 ? numbering.cell_tags : s == 1 ? numbering.facet_tags : numbering.lower_tags[s - 2];
    for (std::size_t i = 0; i < sets[s].classes->size(); ++i) {
      const std::size_t tag = tags[i];
      blocks[{(*sets[s].classes)[i], sets[s].type}].push_back({tag, &sets[s], i});
      ++count, lowest = std::min(lowest, tag), highest = std::max(highest, tag);
    }
  }
  if (count == 0) return;
  out.put("$Elements\n");
  put_count(out, blocks.size()), out.put(" "), put_count(out, count), out.put(" ");
  put_count(out, lowest), out.put(" "), put_count(out, highest), out.put("\n");
  for (const auto& [key, elements] : blocks) {
    out.put(static_cast<std::int64_t>(key.first.dim)).put(" ").put(static_cast<std::int64_t>(pieces.at(key.first).tag))
        .put(" ").put(static_cast<std::int64_t>(key.second)).put(" ");
    put_count(out, elements.size()), out.put("\n");
    for (const Element& e : elements) {
      put_count(out, e.tag);
      for (std::size_t k = 0; k < e.set->nodes; ++k)
        out.put(" "), put_count(out, numbering.node_tags[(*e.set->vertices)[e.index * e.set->nodes + k]]);
      out.put("\n");
    }
  }
  out.put("$EndElements\n");
}

}  // namespace

StagedMeshFile::StagedMeshFile(std::unique_ptr<OutputFile> file) : file_(std::move(file)) {}
StagedMeshFile::~StagedMeshFile() = default;
StagedMeshFile::StagedMeshFile(StagedMeshFile&&) noexcept = default;
StagedMeshFile& StagedMeshFile::operator=(StagedMeshFile&&) noexcept = default;
void StagedMeshFile::commit() { file_->commit(); }

StagedMeshFile stage_msh_part(const MeshData& mesh, const PartNumbering& numbering, const std::filesystem::path& file) {
  if (file.extension() != ".msh") throw MeshFileError(file, "the parts of a partitioned mesh are written as .msh 4.1 files");
  bool fits = numbering.node_tags.size() == mesh.vertex_count() && numbering.cell_tags.size() == mesh.cell_count() &&
              numbering.facet_tags.size() == mesh.facet_count() && numbering.lower_tags.size() == mesh.lower.size();
  for (std::size_t s = 0; fits && s < mesh.lower.size(); ++s) fits = numbering.lower_tags[s].size() == mesh.lower[s].classes.size();
  if (!fits) throw std::invalid_argument("stage_msh_part: the numbering does not fit the part");
  auto out = std::make_unique<OutputFile>(file);
  const auto pieces = pieces_of(mesh, numbering);
  write_msh_header(mesh, *out, false);
  write_pieces(pieces, numbering, *out);
  write_nodes(mesh, pieces, numbering, *out);
  write_elements(mesh, pieces, numbering, *out);
  out->finish();
  return StagedMeshFile(std::move(out));
}

}  // namespace meshswap::io
