#pragma once
// TetSplitMesh: a tetrahedral mesh that only grows, by splitting the tetrahedron that strictly
// contains a new point into four (1 -> 4). No swaps, ever. One 32-byte record per tet (a walk
// step reads one cache line):
//   vertex[j]      the vertices of the tet, positively oriented (exact orient3d > 0);
//   neighbour[i]   the face across the tet's face opposite vertex[i], encoded 4t' + i' (t' the
//                  tet there, i' its vertex opposite the shared face), or kNone on the boundary.
// Invariant: the face code f = 4t + i and g = neighbour(t, i) name each other
// (neighbour(g / 4, g % 4) == f) and the same three vertices.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace meshswap::gen {

class TetSplitMesh {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  enum class Insertion {
    inserted,             ///< p was strictly inside a tet, which is now split into four
    not_strictly_inside,  ///< p is on a face, an edge or a vertex: the mesh is unchanged
    outside,              ///< p is outside the mesh: the mesh is unchanged
  };

  struct Arrays {
    std::vector<double> xyz;          ///< 3 per vertex
    std::vector<std::uint32_t> tets;  ///< 4 per tet
  };

  /// Starts from `tets` (4 vertex indices each, into `xyz`), which must be positively
  /// oriented, with no face on more than two of them, and cover a convex domain (the walk
  /// assumes it). Throws std::invalid_argument otherwise. `walk_seed` drives the walk's
  /// choices, so that the same seed gives the same mesh.
  TetSplitMesh(std::vector<double> xyz, const std::vector<std::uint32_t>& tets, std::uint64_t walk_seed);

  void reserve(std::size_t vertices, std::size_t tets);

  /// Locates p by walking from the tet last created, and splits the tet strictly containing
  /// it; p becomes vertex vertex_count() - 1.
  Insertion insert(const double* p);

  std::size_t vertex_count() const { return xyz_.size() / 3; }
  std::size_t tet_count() const { return tets_.size(); }
  const std::vector<double>& xyz() const { return xyz_; }
  std::uint32_t vertex(std::size_t t, unsigned j) const { return tets_[t].vertex[j]; }
  std::uint32_t neighbour(std::size_t t, unsigned i) const { return tets_[t].neighbour[i]; }

  /// The face codes 4t + i of the faces with no neighbour, increasing.
  std::vector<std::uint32_t> boundary_faces() const;

  Arrays release() &&;

 private:
  struct alignas(32) Tet {
    std::array<std::uint32_t, 4> vertex;
    std::array<std::uint32_t, 4> neighbour;
  };

  struct Location {
    std::uint32_t tet;
    Insertion status;
  };

  Location locate(const double* p);
  unsigned random_face();
  void split(std::uint32_t t, std::uint32_t v);
  std::uint32_t& across(std::uint32_t face) { return tets_[face >> 2].neighbour[face & 3u]; }

  std::vector<double> xyz_;
  std::vector<Tet> tets_;
  std::uint32_t last_ = 0;
  std::uint64_t walk_state_;
  std::uint64_t walk_bits_ = 0;  // 2 bits per random face, walk_bits_left_ draws left
  unsigned walk_bits_left_ = 0;
};

}  // namespace meshswap::gen
