// CgalMeshApi3: the cavity calls (replaceCavities and the cavity streams). A stream's
// batches are applied as they come, on the caller's thread: its answers are collected later.
#include <string>

#include "cgal_cavity_check_3.hpp"
#include "cgal_mesh_api_3.hpp"
#include "db/error.hpp"

namespace meshswap::cgal {

using db::DbError;
using db::ErrorCode;
using Id = CgalMeshApi3::Id;

namespace {

void no_tag(Id tag, const char* call) {
  if (tag != 0) throw DbError(ErrorCode::not_supported, call, "a tag (the CGAL database holds no tags)");
}

/// Offsets of `parts` parts into a list of `size` entries (times `per`): 0 first, rising, the
/// last one at the end.
void check_offsets(std::span<const std::int32_t> offsets, std::size_t parts, std::size_t size, std::size_t per,
                   const char* what, const char* call) {
  bool ok = offsets.size() == parts + 1 && offsets[0] == 0 &&
            static_cast<std::size_t>(offsets.back()) * per == size;
  for (std::size_t k = 0; ok && k < parts; ++k) ok = offsets[k] <= offsets[k + 1];
  if (!ok) throw DbError(ErrorCode::bad_array_size, call, std::string(what) + " do not fit the lists they cut");
}

}  // namespace

void CgalMeshApi3::apply_cavities(const Cavities& in, std::vector<Id>& cells, std::vector<Id>& facets,
                                  const char* call) {
  CgalEntities3& m = mesh(call);
  if (in.oldOffsets.empty()) throw DbError(ErrorCode::bad_array_size, call, "oldOffsets is empty");
  const std::size_t cavities = in.oldOffsets.size() - 1;
  if (in.oldMade.size() != in.oldCells.size())
    throw DbError(ErrorCode::bad_array_size, call, "oldMade is not as long as oldCells");
  if (in.newBoundaries.size() != cavities)
    throw DbError(ErrorCode::bad_array_size, call, "one newBoundaries entry per cavity expected");
  check_offsets(in.oldOffsets, cavities, in.oldCells.size(), 1, "oldOffsets", call);
  check_offsets(in.newOffsets, cavities, in.newVertices.size(), 4, "newOffsets", call);
  for (std::size_t k = 0; k < cavities; ++k) {
    const std::string where = std::string(call) + " (cavity " + std::to_string(k) + ")";
    std::vector<CgalEntities3::Cell> old_cells;
    for (auto i = static_cast<std::size_t>(in.oldOffsets[k]); i < static_cast<std::size_t>(in.oldOffsets[k + 1]); ++i) {
      const std::uint32_t made = in.oldMade[i];
      if (made > cells.size())
        throw DbError(ErrorCode::invalid_entity_handle, where, "oldMade " + std::to_string(made) + ": no such new cell");
      old_cells.push_back(m.cell(made > 0 ? cells[made - 1] : in.oldCells[i], where.c_str()));
    }
    std::vector<std::array<CgalEntities3::Vertex, 4>> new_cells;
    for (auto c = static_cast<std::size_t>(in.newOffsets[k]); c < static_cast<std::size_t>(in.newOffsets[k + 1]); ++c) {
      std::array<CgalEntities3::Vertex, 4> v;
      for (std::size_t j = 0; j < 4; ++j) v[j] = m.vertex(in.newVertices[4 * c + j], where.c_str());
      new_cells.push_back(v);
    }
    const CgalEntities3::Model boundary = m.model_face(in.newBoundaries[k], where.c_str());
    check_cgal_cavity(m, old_cells, new_cells, boundary, where);
    for (const auto& c : m.replace(old_cells, new_cells, boundary)) {
      cells.push_back(m.cell_id(c));
      for (const auto& f : m.view().cell_faces(c)) facets.push_back(m.facet_id(f));
    }
  }
}

void CgalMeshApi3::replaceCavities(Id set, Id tag, std::span<const Id> oldCells, std::span<const std::uint32_t> oldMade,
                                   std::span<const std::int32_t> oldOffsets, std::span<const Id> newVertices,
                                   std::span<const std::int32_t> newOffsets, std::span<const Id> newBoundaries,
                                   std::vector<Id>& cells, std::vector<Id>& cellFacets) {
  const char* call = "replaceCavities";
  root_only(set, call);
  no_tag(tag, call);
  cells.clear();
  cellFacets.clear();
  apply_cavities({oldCells, oldMade, oldOffsets, newVertices, newOffsets, newBoundaries}, cells, cellFacets, call);
}

// ---- cavity streams -----------------------------------------------------------------------------

CgalInstance3::Stream& CgalMeshApi3::stream_of(Id stream, const char* call) {
  const auto it = instance_->streams.find(stream);
  if (it == instance_->streams.end())
    throw DbError(ErrorCode::invalid_argument, call, "no open cavity stream " + std::to_string(stream));
  return it->second;
}

Id CgalMeshApi3::openCavityStream(Id set, Id tag) {
  const char* call = "openCavityStream";
  root_only(set, call);
  no_tag(tag, call);
  mesh(call);
  const Id handle = (Id{6} << 56) | ++instance_->handles_given;
  instance_->streams[handle];
  return handle;
}

void CgalMeshApi3::streamCavities(Id stream, std::span<const Id> oldCells, std::span<const std::uint32_t> oldMade,
                                  std::span<const std::int32_t> oldOffsets, std::span<const Id> newVertices,
                                  std::span<const std::int32_t> newOffsets, std::span<const Id> newBoundaries) {
  CgalInstance3::Stream& s = stream_of(stream, "streamCavities");
  if (s.failure) throw *s.failure;
  try {
    apply_cavities({oldCells, oldMade, oldOffsets, newVertices, newOffsets, newBoundaries}, s.cells, s.facets,
                   "streamCavities");
  } catch (const glue::ApiError& e) {
    s.failure = e;  // ends the stream: every later call on it fails so
    throw;
  }
}

void CgalMeshApi3::collectCavities(Id stream, std::vector<Id>& cells, std::vector<Id>& cellFacets) {
  CgalInstance3::Stream& s = stream_of(stream, "collectCavities");
  if (s.failure) throw *s.failure;
  cells = std::move(s.cells);
  cellFacets = std::move(s.facets);
  s.cells.clear();
  s.facets.clear();
}

void CgalMeshApi3::closeCavityStream(Id stream) {
  stream_of(stream, "closeCavityStream");
  instance_->streams.erase(stream);
}

}  // namespace meshswap::cgal
