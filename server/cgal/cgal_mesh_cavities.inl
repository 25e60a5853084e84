// CgalMeshApi: the cavity calls (replaceCavities and the cavity streams), part of
// cgal_mesh_api.cpp (which instantiates them for 2D and 3D). A stream's batches are applied
// as they come, on the caller's thread: its answers are collected later.
#include <string>

#include "api/cavity_lists.hpp"
#include "cgal_mesh_api.hpp"
#include "db/error.hpp"

namespace meshswap::cgal {

using db::DbError;
using db::ErrorCode;

namespace {

void no_tag(Id tag, const char* call) {
  if (tag != 0) throw DbError(ErrorCode::not_supported, call, "a tag (the CGAL database holds no tags)");
}

}  // namespace

template <typename Entities>
void CgalMeshApi<Entities>::apply_cavities(const Cavities& in, std::vector<Id>& cells, std::vector<Id>& facets,
                                  const char* call) {
  Entities& m = mesh(call);
  constexpr std::size_t per = Entities::kDim + 1;
  const std::size_t cavities = api::check_cavity_lists(in, per, call);
  for (std::size_t k = 0; k < cavities; ++k) {
    const std::string where = std::string(call) + " (cavity " + std::to_string(k) + ")";
    std::vector<typename Entities::Cell> old_cells;
    for (auto i = static_cast<std::size_t>(in.oldOffsets[k]); i < static_cast<std::size_t>(in.oldOffsets[k + 1]); ++i) {
      const std::uint32_t made = in.oldMade[i];
      if (made > cells.size())
        throw DbError(ErrorCode::invalid_entity_handle, where, "oldMade " + std::to_string(made) + ": no such new cell");
      old_cells.push_back(m.cell(made > 0 ? cells[made - 1] : in.oldCells[i], where.c_str()));
    }
    std::vector<typename Entities::NewCell> new_cells;
    for (auto c = static_cast<std::size_t>(in.newOffsets[k]); c < static_cast<std::size_t>(in.newOffsets[k + 1]); ++c) {
      typename Entities::NewCell v;
      for (std::size_t j = 0; j < per; ++j) v[j] = m.vertex(in.newVertices[per * c + j], where.c_str());
      new_cells.push_back(v);
    }
    m.apply_cavity(old_cells, new_cells, m.model_face(in.newBoundaries[k], where.c_str()), where, cells, facets);
  }
}

template <typename Entities>
void CgalMeshApi<Entities>::replaceCavities(Id set, Id tag, std::span<const Id> oldCells, std::span<const std::uint32_t> oldMade,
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

template <typename Entities>
typename CgalInstance<Entities>::Stream& CgalMeshApi<Entities>::stream_of(Id stream, const char* call) {
  const auto it = instance_->streams.find(stream);
  if (it == instance_->streams.end())
    throw DbError(ErrorCode::invalid_argument, call, "no open cavity stream " + std::to_string(stream));
  return it->second;
}

template <typename Entities>
Id CgalMeshApi<Entities>::openCavityStream(Id set, Id tag) {
  const char* call = "openCavityStream";
  root_only(set, call);
  no_tag(tag, call);
  mesh(call);
  const Id handle = (Id{6} << 56) | ++instance_->handles_given;
  instance_->streams[handle];
  return handle;
}

template <typename Entities>
void CgalMeshApi<Entities>::streamCavities(Id stream, std::span<const Id> oldCells, std::span<const std::uint32_t> oldMade,
                                  std::span<const std::int32_t> oldOffsets, std::span<const Id> newVertices,
                                  std::span<const std::int32_t> newOffsets, std::span<const Id> newBoundaries) {
  auto& s = stream_of(stream, "streamCavities");
  if (s.failure) throw *s.failure;
  try {
    apply_cavities({oldCells, oldMade, oldOffsets, newVertices, newOffsets, newBoundaries}, s.cells, s.facets,
                   "streamCavities");
  } catch (const glue::ApiError& e) {
    s.failure = e;  // ends the stream: every later call on it fails so
    throw;
  }
}

template <typename Entities>
void CgalMeshApi<Entities>::collectCavities(Id stream, std::vector<Id>& cells, std::vector<Id>& cellFacets) {
  auto& s = stream_of(stream, "collectCavities");
  if (s.failure) throw *s.failure;
  cells = std::move(s.cells);
  cellFacets = std::move(s.facets);
  s.cells.clear();
  s.facets.clear();
}

template <typename Entities>
void CgalMeshApi<Entities>::closeCavityStream(Id stream) {
  stream_of(stream, "closeCavityStream");
  instance_->streams.erase(stream);
}

}  // namespace meshswap::cgal
