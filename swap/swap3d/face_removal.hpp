#pragma once
// Multi-face removal (Shewchuk, "Two discrete optimization algorithms for the topological
// improvement of tetrahedral meshes", 2002): the dual of the edge swap. Faces sandwiched
// between two vertices u and w (each face t with both tets (t, u) and (t, w) in the mesh)
// are removed with their tets, and the edge (w, u) made in their place.
//
//   side view                         seen from u, looking down towards w
//
//            u                               p_2 ------- p_1
//          / | \                            /  \   t_1   / \     G: the removed faces, a
//         /  |  \                        p_3 -- \ ----- /   p_0  triangulated polygon with
//   p_i -/---+---\- p_{i+1}                \  t_2 \ t_0/    /    no vertex inside; its
//        \   |   /                          p_4 --- p_5 ---      boundary p_0 .. p_{k-1}
//         \  |  /                                                (k = |G| + 2) turns
//          \ | /                       2|G| old tets (t, u), (t, w)  counter-clockwise seen
//            w                         -> k new tets (w, u, p_i, p_{i+1})  from u
//
// This is exactly an edge swap read backwards: the new tets are those around the edge (s, n)
// = (w, u) with ring p_0 .. p_{k-1} (edge_star.hpp), and the old ones those of the ring
// triangulation G (edge_ring.hpp). Which faces to remove is chosen over a tree of candidate
// faces grown from one face across its edges (the walk: sandwich_walk.hpp): for each edge
// (p, q) of a chosen face, either the edge stays on G's boundary and the new tet
// (w, u, p, q) is made, or the face across it joins G. A face alone (|G| = 1) is the 2-3 flip.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "swap3d/edge_ring.hpp"

namespace meshswap::swap {

/// One candidate face of the tree. Its vertices index the problem's points, in the order
/// that makes (v[0], v[1], v[2], u) positive (counter-clockwise seen from u).
struct SandwichTriangle {
  static constexpr int kNone = -1;    ///< nothing to remove across this edge
  static constexpr int kParent = -2;  ///< the edge this face was reached across
  std::array<int, 3> v;
  /// next[k]: the tree index of the face across the edge (v[k], v[k+1 mod 3]), whose index
  /// is larger than this one's (a tree in breadth-first order, the root at 0), or kNone or kParent.
  std::array<int, 3> next;
};

/// The arguments of best_face_removal, not owned.
struct FaceRemovalProblem {
  const Point& u;
  const Point& w;
  std::span<const Point> points;
  std::span<const SandwichTriangle> tree;  ///< at least the root
  const TetQuality& quality;
  std::optional<double> must_beat;  ///< only a choice whose worst new tet is above it is wanted
};

struct FaceRemovalChoice {
  std::vector<int> faces;                 ///< the removed faces, tree indices, ascending (the root first)
  std::vector<std::array<int, 2>> edges;  ///< G's boundary edges (p, q), each the new tet (w, u, p, q)
  double worst;                           ///< min quality over the new tets
};

/// The set of faces G (the root and faces connected to it across edges in the tree) whose
/// new tets are all strictly positive (exact orient3d) and whose worst new tet is best;
/// std::nullopt when none is valid or none beats must_beat. Tie rule: an edge stays on G's
/// boundary unless crossing it is strictly better, so G is the smallest of the best choices.
/// A boundary that passes a vertex twice is refused (std::nullopt): the new tets would not
/// be a ball around the edge.
///
/// `quality` is called only on positive tets, at most once per edge of the tree.
std::optional<FaceRemovalChoice> best_face_removal(const FaceRemovalProblem& p);

}  // namespace meshswap::swap
