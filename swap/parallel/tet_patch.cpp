#include "parallel/tet_patch.hpp"

#include "support/cavity_faces.hpp"

#include <algorithm>
#include <bit>

namespace meshswap::swap {

namespace {

// Face i of a positive tet (0 1 2 3) is opposite vertex i.
constexpr int kPatchTetFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

std::array<std::uint32_t, 3> sorted_face(const std::array<std::uint32_t, 4>& v, int i) {
  std::array<std::uint32_t, 3> f{v[kPatchTetFace[i][0]], v[kPatchTetFace[i][1]], v[kPatchTetFace[i][2]]};
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

void TetPatch::load(const TetSoup& soup, std::span<const std::uint32_t> members, std::span<const std::uint8_t> unsettled,
                    VertexMap& map) {
  model_dims_ = &soup.model_dims;
  soup_vertex_.clear();
  coords_.clear();
  cells_.clear();
  faces_.clear();
  free_cells_.clear();
  free_faces_.clear();
  log_ = {};
  add_vertices(soup, members, map);
  add_cells_and_faces(soup, members, map);
  for (std::uint32_t g : soup_vertex_) map[g] = kNone;
  mark_seams();
  hot_.assign(soup_vertex_.size(), unsettled.empty() ? 1 : 0);
  if (!unsettled.empty()) {
    for (std::size_t v = 0; v < hot_.size(); ++v) hot_[v] = unsettled[soup_vertex_[v]];
  }
}

TetPatch::FaceSlot& TetPatch::face_slot(const std::array<std::uint32_t, 3>& key) {
  const std::size_t mask = table_.size() - 1;
  const std::uint64_t h =
      (key[0] * 0x9E3779B97F4A7C15ull) ^ (key[1] * 0xC2B2AE3D27D4EB4Full) ^ (key[2] * 0x165667B19E3779F9ull);
  for (std::size_t i = (h >> 17) & mask;; i = (i + 1) & mask) {
    TableEntry& e = table_[i];
    if (e.face == kNone) {
      e.key = key;
      return e.face;
    }
    if (e.key == key) return e.face;
  }
}

void TetPatch::add_vertices(const TetSoup& soup, std::span<const std::uint32_t> members, VertexMap& map) {
  soup_vertex_.reserve(members.size() / 4 + 16);
  for (std::uint32_t c : members) {
    for (std::uint32_t g : soup.cells[c]) {
      if (map[g] != kNone) continue;
      map[g] = static_cast<std::uint32_t>(soup_vertex_.size());
      soup_vertex_.push_back(g);
    }
  }
  coords_.reserve(soup_vertex_.size());
  for (std::uint32_t g : soup_vertex_) coords_.push_back(soup.coords[g]);
}

void TetPatch::add_cells_and_faces(const TetSoup& soup, std::span<const std::uint32_t> members, const VertexMap& map) {
  cells_.reserve(members.size() + members.size() / 4);
  faces_.reserve(2 * members.size() + members.size() / 2 + 16);
  table_.assign(std::bit_ceil(4 * members.size() + 32), TableEntry{{}, kNone});
  for (std::uint32_t m : members) {
    PatchCell cell{};
    for (int i = 0; i < 4; ++i) cell.vertices[i] = map[soup.cells[m][i]];
    cell.region = soup.regions[m];
    cell.id = soup.ids[m];
    cell.live = true;
    for (int i = 0; i < 4; ++i) {
      FaceSlot& f = face_slot(sorted_face(cell.vertices, i));
      if (f == kNone) f = add_face(sorted_face(cell.vertices, i), soup.face_models[m][i]);
      cell.faces[i] = f;
    }
    add_cell(cell);
  }
}

// Seam faces get their own model.
void TetPatch::mark_seams() {
  on_seam_.assign(soup_vertex_.size(), 0);
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    PatchFace& face = faces_[f];
    if (face.cells[1] != kNone || model_dim(face.model) != 3) continue;
    face.model = -2 - static_cast<Model>(f);
    for (Vertex v : face.vertices) on_seam_[v] = 1;
  }
  seam_read_.assign(faces_.size(), 0);
}

TetPatch::FaceSlot TetPatch::add_face(const std::array<Vertex, 3>& sorted, Model model) {
  if (free_faces_.empty()) {
    faces_.push_back(PatchFace{sorted, {kNone, kNone}, model, model, 0, 1});
    return static_cast<FaceSlot>(faces_.size() - 1);
  }
  const FaceSlot f = free_faces_.back();
  free_faces_.pop_back();
  PatchFace& face = faces_[f];
  face = PatchFace{sorted, {kNone, kNone}, model, model, face.generation, 1};
  return f;
}

void TetPatch::kill_face(FaceSlot f) {
  faces_[f].live = 0;
  ++faces_[f].generation;  // a Face kept from before names no live face now
  free_faces_.push_back(f);
}

// Attached to its faces.
TetPatch::Cell TetPatch::add_cell(const PatchCell& cell) {
  Cell c;
  if (free_cells_.empty()) {
    c = static_cast<Cell>(cells_.size());
    cells_.push_back(cell);
  } else {
    c = free_cells_.back();
    free_cells_.pop_back();
    cells_[c] = cell;
  }
  for (FaceSlot f : cell.faces) attach(f, c);
  return c;
}

void TetPatch::attach(FaceSlot f, Cell c) {
  auto& side = faces_[f].cells;
  (side[0] == kNone ? side[0] : side[1]) = c;
}

LargeVector<TetPatch::Face> TetPatch::faces_in_scope() const {
  LargeVector<Face> out;
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const Face named = name(static_cast<FaceSlot>(f));
    if (faces_[f].live && in_scope(named)) out.push_back(named);
  }
  return out;
}

std::vector<TetPatch::Cell> TetPatch::replace_cells(std::span<const Cell> old_cells,
                                                    std::span<const std::array<Vertex, 4>> new_cells,
                                                    Model new_boundary) {
  // Inner faces go, kept ones bound the cavity (told apart before any cell leaves its faces).
  const Model region = cells_[old_cells[0]].region;
  log_swap(old_cells, new_cells, new_boundary);
  created_.clear();
  auto faces_of = [&](Cell c) -> const auto& { return cells_[c].faces; };
  split_cavity_faces<Cell, FaceSlot>(old_cells, faces_of, [&](FaceSlot f) -> auto& { return faces_[f].cells; }, kept_,
                                     inner_);
  for (Cell c : old_cells) {
    for (FaceSlot f : faces_of(c)) leave_face(faces_[f].cells, c, kNone);
    cells_[c].live = false;
  }
  free_cells_.insert(free_cells_.end(), old_cells.rbegin(), old_cells.rend());
  for (FaceSlot f : inner_) kill_face(f);
  // The new cells' faces are the kept ones and those they make themselves (a cavity touches
  // no face outside it).
  std::vector<Cell> made;
  made.reserve(new_cells.size());
  for (const auto& vertices : new_cells) {
    // Its place among the patch's new cells: log_swap has listed this swap's.
    const std::uint64_t place = log_.new_cells.size() - new_cells.size() + made.size();
    PatchCell cell{vertices, {}, region, true, SwapLog::kMadeInPatch | place};
    for (int i = 0; i < 4; ++i) {
      const auto key = sorted_face(vertices, i);
      auto same = [&](FaceSlot f) { return faces_[f].vertices == key; };
      FaceSlot f = kNone;
      if (auto found = std::find_if(kept_.begin(), kept_.end(), same); found != kept_.end()) {
        f = *found;
      } else if (auto mine = std::find_if(created_.begin(), created_.end(), same); mine != created_.end()) {
        f = *mine;
      } else {
        f = add_face(key, region);
        created_.push_back(f);
      }
      cell.faces[i] = f;
    }
    made.push_back(add_cell(cell));
    for (Vertex v : vertices) hot_[v] = 1;
  }
  for (FaceSlot f : created_) {
    if (faces_[f].cells[1] == kNone) faces_[f].model = faces_[f].soup_model = new_boundary;
  }
  // Cavity faces left without a cell (a boundary reconfiguration replaced them) go too.
  for (FaceSlot f : kept_) {
    if (faces_[f].cells[0] == kNone) kill_face(f);
  }
  return made;
}

void TetPatch::log_swap(std::span<const Cell> old_cells, std::span<const std::array<Vertex, 4>> new_cells,
                        Model new_boundary) {
  log_.swaps.push_back({static_cast<std::uint32_t>(log_.old_ids.size()), static_cast<std::uint32_t>(old_cells.size()),
                        static_cast<std::uint32_t>(log_.new_cells.size()), static_cast<std::uint32_t>(new_cells.size()),
                        new_boundary});
  for (Cell c : old_cells) log_.old_ids.push_back(cells_[c].id);
  for (const auto& v : new_cells) {
    log_.new_cells.push_back({soup_vertex_[v[0]], soup_vertex_[v[1]], soup_vertex_[v[2]], soup_vertex_[v[3]]});
  }
}

void TetPatch::emit_cells(TetSoup& out) const {
  for (const PatchCell& cell : cells_) {
    if (!cell.live) continue;
    std::array<std::uint32_t, 4> vertices{};
    std::array<std::int32_t, 4> models{};
    for (int i = 0; i < 4; ++i) {
      vertices[i] = soup_vertex_[cell.vertices[i]];
      models[i] = faces_[cell.faces[i]].soup_model;
    }
    out.push_back(vertices, cell.region, models, cell.id);
  }
}

void TetPatch::emit_unsettled(std::vector<std::uint32_t>& out) const {
  std::vector<std::uint8_t> flagged(soup_vertex_.size(), 0);
  for (const PatchCell& cell : cells_) {
    if (!cell.live || !(cell.id & SwapLog::kMadeInPatch)) continue;
    for (Vertex v : cell.vertices) flagged[v] |= on_seam_[v];
  }
  for (std::size_t f = 0; f < seam_read_.size(); ++f) {
    if (!seam_read_[f]) continue;
    for (Vertex v : faces_[f].vertices) flagged[v] = 1;
  }
  for (std::size_t v = 0; v < flagged.size(); ++v) {
    if (flagged[v]) out.push_back(soup_vertex_[v]);
  }
}

}  // namespace meshswap::swap
