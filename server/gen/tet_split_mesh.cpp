#include "gen/tet_split_mesh.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "gen/face_sides.hpp"
#include "geometry/predicates.hpp"

namespace meshswap::gen {
namespace {

using Face = std::array<std::uint32_t, 3>;

// Largest tet count whose face codes 4t + i all fit below kNone.
constexpr std::size_t kMaxTets = (std::size_t{TetSplitMesh::kNone} - 3) / 4;

Face sorted_face(const std::uint32_t* tet, unsigned opposite) {
  Face f{};
  unsigned k = 0;
  for (unsigned j = 0; j < 4; ++j) {
    if (j != opposite) f[k++] = tet[j];
  }
  std::sort(f.begin(), f.end());
  return f;
}

void check_tets(const std::vector<double>& xyz, const std::vector<std::uint32_t>& tets) {
  if (xyz.size() % 3 != 0 || tets.size() % 4 != 0 || tets.empty() || tets.size() / 4 > kMaxTets) {
    throw std::invalid_argument(
        "TetSplitMesh: need 3 coordinates per vertex, 4 vertices per tet, and 1 to 2^30 - 1 tets");
  }
  const std::size_t n = xyz.size() / 3;
  for (std::size_t t = 0; t < tets.size() / 4; ++t) {
    const std::uint32_t* v = &tets[4 * t];
    if (std::any_of(v, v + 4, [n](std::uint32_t i) { return i >= n; })) {
      throw std::invalid_argument("TetSplitMesh: tet " + std::to_string(t) +
                                  " names a vertex beyond the " + std::to_string(n) + " given");
    }
    if (geom::orient3d(&xyz[3 * v[0]], &xyz[3 * v[1]], &xyz[3 * v[2]], &xyz[3 * v[3]]) <= 0) {
      throw std::invalid_argument("TetSplitMesh: tet " + std::to_string(t) +
                                  " is not positively oriented");
    }
  }
}

// Pairs up the faces with the same vertex set; faces left alone are on the boundary.
std::vector<std::uint32_t> match_faces(const std::vector<std::uint32_t>& tets) {
  std::vector<std::pair<Face, std::uint32_t>> faces;
  for (std::uint32_t f = 0; f < tets.size(); ++f) {
    faces.emplace_back(sorted_face(&tets[f & ~3u], f & 3u), f);
  }
  std::sort(faces.begin(), faces.end());
  std::vector<std::uint32_t> neighbours(tets.size(), TetSplitMesh::kNone);
  for (std::size_t k = 0; k + 1 < faces.size(); ++k) {
    if (faces[k].first != faces[k + 1].first) continue;
    if (k + 2 < faces.size() && faces[k + 2].first == faces[k].first) {
      throw std::invalid_argument("TetSplitMesh: a face is on more than two tets (tet " +
                                  std::to_string(faces[k].second / 4) + ")");
    }
    neighbours[faces[k].second] = faces[k + 1].second;
    neighbours[faces[k + 1].second] = faces[k].second;
    ++k;
  }
  return neighbours;
}

// splitmix64: a few cycles per draw, and the same sequence everywhere.
std::uint64_t next_bits(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

TetSplitMesh::TetSplitMesh(std::vector<double> xyz, const std::vector<std::uint32_t>& tets,
                           std::uint64_t walk_seed)
    : xyz_(std::move(xyz)), walk_state_(walk_seed) {
  check_tets(xyz_, tets);
  const std::vector<std::uint32_t> neighbours = match_faces(tets);
  tets_.resize(tets.size() / 4);
  for (std::size_t t = 0; t < tets_.size(); ++t) {
    std::copy_n(&tets[4 * t], 4, tets_[t].vertex.begin());
    std::copy_n(&neighbours[4 * t], 4, tets_[t].neighbour.begin());
  }

}

void TetSplitMesh::reserve(std::size_t vertices, std::size_t tets) {
  xyz_.reserve(3 * vertices);
  tets_.reserve(tets);
}

TetSplitMesh::Insertion TetSplitMesh::insert(const double* p) {
  if (tet_count() + 3 > kMaxTets) {
    throw std::length_error("TetSplitMesh: more than " + std::to_string(kMaxTets) + " tets");
  }
  const Location at = locate(p);
  if (at.status != Insertion::inserted) return at.status;
  xyz_.insert(xyz_.end(), p, p + 3);
  split(at.tet, static_cast<std::uint32_t>(vertex_count() - 1));
  return Insertion::inserted;
}

std::vector<std::uint32_t> TetSplitMesh::boundary_faces() const {
  std::vector<std::uint32_t> faces;
  for (std::uint32_t t = 0; t < tets_.size(); ++t) {
    for (unsigned i = 0; i < 4; ++i) {
      if (tets_[t].neighbour[i] == kNone) faces.push_back(4 * t + i);
    }
  }
  return faces;
}

TetSplitMesh::Arrays TetSplitMesh::release() && {
  Arrays out{std::move(xyz_), {}};
  out.tets.reserve(4 * tets_.size());
  for (const Tet& tet : tets_) out.tets.insert(out.tets.end(), tet.vertex.begin(), tet.vertex.end());
  tets_ = decltype(tets_)();  // frees it ("= {}" would assign an empty list and keep it)
  return out;
}

unsigned TetSplitMesh::random_face() {
  if (walk_bits_left_ == 0) {
    walk_bits_ = next_bits(walk_state_);
    walk_bits_left_ = 32;
  }
  --walk_bits_left_;
  const auto face = static_cast<unsigned>(walk_bits_ & 3u);
  walk_bits_ >>= 2;
  return face;
}

// Remembering stochastic walk (Devillers, Pion, Teillaud 2002): in each tet, test the faces
// from a random one on, skipping the face just crossed (p is known to be strictly on its
// inner side), and cross the first face that has p strictly beyond it. The random start makes
// the walk terminate (with probability 1) in any triangulation, where a fixed order may cycle.
// When no face has p beyond it, p is in the closed tet, strictly inside unless a face plane
// holds it. The records of the tets the walk may enter next are prefetched while the current
// one is tested: a step costs about one memory latency.
TetSplitMesh::Location TetSplitMesh::locate(const double* p) {
  std::uint32_t t = last_;
  unsigned entry = 4;
  for (;;) {
    const Tet& tet = tets_[t];
    for (unsigned i = 0; i < 4; ++i) {
      if (i != entry && tet.neighbour[i] != kNone) __builtin_prefetch(&tets_[tet.neighbour[i] >> 2]);
    }
    const double* const corner[4] = {&xyz_[3 * tet.vertex[0]], &xyz_[3 * tet.vertex[1]],
                                     &xyz_[3 * tet.vertex[2]], &xyz_[3 * tet.vertex[3]]};
    const FaceSides sides(corner, p);
    const unsigned start = random_face();
    unsigned exit = 4;
    bool on_plane = false;
    for (unsigned k = 0; k < 4 && exit == 4; ++k) {
      const unsigned i = (start + k) & 3u;
      if (i == entry) continue;
      const int side = sides.of(i);
      if (side < 0) exit = i;
      on_plane = on_plane || side == 0;
    }
    if (exit == 4) return {t, on_plane ? Insertion::not_strictly_inside : Insertion::inserted};
    const std::uint32_t next = tet.neighbour[exit];
    if (next == kNone) return {t, Insertion::outside};
    t = next >> 2;
    entry = next & 3u;
  }
}

// t = (v0 v1 v2 v3) split at p (vertex v) into T_i = t with v_i replaced by p, i = 0..3:
//
//              v3             T_i keeps t's face opposite v_i (now opposite p) and the outer
//             /|\             neighbour there. T_i's face opposite v_j (j != i) is
//            / | \            {p, v_k, v_l} = T_j's face opposite v_i, so
//           /  p  \           neighbour(T_i, j) = 4 T_j + i.
//          v0 -|-- v2         T_0 keeps t's index, T_1..T_3 are appended. Each T_i is
//            \ | /            positive: p is strictly on v_i's side of the face opposite v_i.
//             \|/
//              v1
void TetSplitMesh::split(std::uint32_t t, std::uint32_t v) {
  const auto n = static_cast<std::uint32_t>(tet_count());
  const std::array<std::uint32_t, 4> id = {t, n, n + 1, n + 2};
  const Tet old = tets_[t];
  tets_.resize(n + 3);
  for (unsigned i = 0; i < 4; ++i) {
    Tet& piece = tets_[id[i]];
    for (unsigned j = 0; j < 4; ++j) {
      piece.vertex[j] = j == i ? v : old.vertex[j];
      piece.neighbour[j] = j == i ? old.neighbour[i] : 4 * id[j] + i;
    }
    if (old.neighbour[i] != kNone) across(old.neighbour[i]) = 4 * id[i] + i;
  }
  last_ = t;
}

}  // namespace meshswap::gen
