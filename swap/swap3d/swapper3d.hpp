#pragma once
// Swapper3D: 3D face and edge swapping over any SwapView3D (the paper's Swap3D).
//
// Each interior face inside one region is classified by face_shape.hpp and the tets around
// the edge involved:
//   crosses_inside                               2-3
//   beyond_edge, the edge in 3 tets              3-2
//   beyond_edge, the edge in N != 3 tets         edge swap of that edge   (N32)
//   coplanar_with_edge, the edge in 4 tets       4-4 (the coplanar diagonal d-e)
//   coplanar_with_edge, boundary edge in 2 tets  2-2, when the boundary is mutable and both
//                                                boundary faces lie on one model face
//   coplanar_with_edge, otherwise                edge swap of that edge   (N44)
// A swap happens only on strict improvement: Delaunay, e strictly inside the circumsphere of
// (a, b, c, d), face swaps only; the quality criteria, the worst tet better by more than
// kImprovementMargin. With recursion, Delaunay checks the faces of every new tet next (most
// recent first); the quality criteria keep every face waiting in a worst-first queue
// (worst_first_queue.hpp), so the worst tet of the mesh is always the next one worked on,
// and the faces of new tets join the queue. A pass's faces are listed by their vertex tuples
// (vertex_tuple_order.hpp; local_of names each face from its vertices' input order too), and
// equal keys in the queue keep that order: the work depends on the mesh alone, not on the
// view. Without recursion, each pass visits the faces in that order and passes repeat until
// one swaps nothing; with it, a pass is one sweep (or one queue
// run), repeated until one swaps nothing. A swap never mixes regions, never
// touches a face on a model face but by a 2-2 within one model face, and never inverts a tet.
// Attempts whose outcome is known are not made (a face or an edge none of whose vertices a
// swap has touched since it last failed: TouchClock, EdgeMemo; for the quality criteria, also
// a face whose failure its two tets decided while neither is newer, and an edge none of whose
// tets is newer than its failure; a worst-first pass holds such faces back from its queue
// until a swap touches them; a Delaunay sweep after the first tries only the faces left
// wanting a swap); which swaps happen, and in which order, never depends on that
// (test_swap3d_skipping.cpp).
//
// With the quality criteria and recursion, once the face passes find nothing, the bad tets
// are attacked (see "the worst tets, attacked" below): each by the best of its six edges' swaps
// (rings of up to max_edge_ring tets) and its four faces' multi-face removals
// (sandwich_walk.hpp, face_removal.hpp); then the face passes run again, until neither finds
// anything.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "geometry/predicates.hpp"
#include "quality/angles.hpp"
#include "swap3d/block_grid.hpp"
#include "swap3d/edge_ring.hpp"
#include "support/edge_memo.hpp"
#include "support/entity_values.hpp"
#include "support/fixed_vector.hpp"
#include "support/index_in.hpp"
#include "support/touch_clock.hpp"
#include "support/vertex_tuple_order.hpp"
#include "swap3d/edge_walk.hpp"
#include "swap3d/sandwich_walk.hpp"
#include "swap3d/swap_view_3d.hpp"
#include "swap3d/tet_measure.hpp"
#include "swap3d/worst_first_queue.hpp"

namespace meshswap::swap {

struct Swap3DSettings {
  CriterionChoice choice;
  bool recursion = true;
  bool edge_swapping = true;    // setEdgeSwapping
  bool boundary_mutable = false;  // setBdryMutable
  int max_edge_ring = kMaxEdgeRing;  // edge swaps of at most this many tets (3..kMaxEdgeRing)
  /// Quality criteria with recursion: once the face passes find nothing, the bad tets are
  /// attacked (Stellar's order), worst first, each by the best of its six edges' swaps and its
  /// four faces' multi-face removals. Bad: a dihedral angle whose sine is below
  /// attack_below_sine (0.4: under 23.6 or over 156.4 degrees), whatever the criterion.
  bool attack_worst = true;
  double attack_below_sine = 0.4;
  /// Work only around bad tets: a face is tried only if a tet of it has a dihedral angle whose
  /// sine is below this (and the attack's bound is this); unset: every face.
  std::optional<double> only_below_sine;
  /// Stop when this time has come, between two swaps (the mesh whole, each swap made or not);
  /// reported as deadline_hit. What is done by then depends on the machine's speed.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  std::size_t max_passes = 1000;  // safety bound; reaching it is reported
  /// Pass over what cannot have changed since it was last tried (TouchClock, EdgeMemo): the
  /// same swaps in the same order, sooner. Off only to check that claim.
  bool skip_unchanged = true;
  /// Worst-first passes over meshes of at least blocked_from_faces faces in scope work block
  /// by block (worst_first_queue.hpp), the mesh's box cut into blocks of about
  /// faces_per_block faces (0: the whole mesh as one block). Smaller meshes, whose data fit
  /// in the cache, are one block: the worst tet of the whole mesh always next.
  std::size_t faces_per_block = 8192;
  std::size_t blocked_from_faces = std::size_t{1} << 17;
};

struct Swap3DResult {
  std::size_t swaps = 0;
  /// The swaps counted as elementary face flips: an edge swap of N tets is N-2 of them
  /// (N-3 2-3 flips and a 3-2), a boundary edge swap of N tets N-1; every face swap is one.
  /// This is how the paper's and the reference tool's swap counts add up (see the README).
  std::size_t flips = 0;
  std::size_t passes = 0;
  std::map<std::string, std::size_t> by_kind;  // "2-3", "3-2", "2-2", "4-4", "edge-N", "bdry-edge-N", "multi-face-M"
  bool pass_limit_hit = false;
  bool deadline_hit = false;
};

/// What a swap was; with the number of old tets it names the report's kind and counts flips.
enum class SwapKind { two_three, three_two, two_two, four_four, edge, boundary_edge, multi_face };

/// "2-3", "3-2", "2-2", "4-4", "edge-N", "bdry-edge-N" (N: the old tets), "multi-face-M" (M: the
/// faces removed, half the old tets).
inline std::string kind_name(SwapKind kind, std::size_t old_tets) {
  switch (kind) {
    case SwapKind::two_three: return "2-3";
    case SwapKind::three_two: return "3-2";
    case SwapKind::two_two: return "2-2";
    case SwapKind::four_four: return "4-4";
    case SwapKind::edge: return "edge-" + std::to_string(old_tets);
    case SwapKind::boundary_edge: return "bdry-edge-" + std::to_string(old_tets);
    case SwapKind::multi_face: return "multi-face-" + std::to_string(old_tets / 2);
  }
  return "?";
}

/// See Swap3DResult::flips.
inline std::size_t flips_of(SwapKind kind, std::size_t old_tets) {
  if (kind == SwapKind::edge) return old_tets - 2;
  if (kind == SwapKind::boundary_edge) return old_tets - 1;
  if (kind == SwapKind::multi_face) return old_tets / 2;  // an edge swap of a ring of M + 2, backwards
  return 1;
}

/// Swaps counted by kind and old tets, named only when asked (kind_name).
class SwapKindCounts {
 public:
  void count(SwapKind kind, std::size_t old_tets) { ++counts_[static_cast<std::size_t>(kind)][old_tets]; }
  std::map<std::string, std::size_t> names() const {
    std::map<std::string, std::size_t> out;
    for (std::size_t k = 0; k < counts_.size(); ++k) {
      for (std::size_t n = 0; n < counts_[k].size(); ++n) {
        if (counts_[k][n] > 0) out[kind_name(static_cast<SwapKind>(k), n)] += counts_[k][n];
      }
    }
    return out;
  }

 private:
  static constexpr std::size_t kMaxOldTets = 64;  // an edge swap has at most 32 tets, a multi-face removal 32
  std::array<std::array<std::size_t, kMaxOldTets + 1>, 7> counts_{};
};

template <SwapView3D View>
class Swapper3D {
 public:
  using Face = typename View::Face;
  using Cell = typename View::Cell;
  using Vertex = typename View::Vertex;
  using Model = typename View::Model;
  using Progress = std::function<void(const Swap3DResult&)>;
  static constexpr std::size_t kProgressFaces = 1 << 16;

  Swapper3D(View& view, Swap3DSettings settings)
      : view_(view),
        settings_(settings),
        quality_(kUnknownQuality, CellIndexOf{&view}),
        clock_(VertexIndexOf{&view}),
        last_failure_(0, FaceIndexOf{&view}),
        born_(0, CellIndexOf{&view}),
        attack_failed_(0, CellIndexOf{&view}),
        removal_failed_(0, FaceIndexOf{&view}),
        start_order_(0, FaceIndexOf{&view}),
        held_(0, FaceIndexOf{&view}),
        wants_(0, FaceIndexOf{&view}) {}

  /// Swaps face f if it should be (and, with recursion, what that makes swappable).
  std::size_t swap(Face f) {
    pending_.clear();
    std::size_t swaps = try_face(f);
    if (swaps && settings_.recursion) swaps += drain_pending();
    pending_.clear();
    return swaps;
  }

  Swap3DResult swap_all(const Progress& progress = {}) {
    touched_complete_ = false;  // swap() may have touched vertices since the last pass
    for (;;) {
      const std::size_t before = result_.swaps;
      if (is_delaunay_criterion() || !settings_.recursion) {
        sweep(progress);
      } else {
        run_worst_first(progress);
      }
      ++result_.passes;
      if (progress) progress(result_);
      if (result_.swaps == before && attacks() && !past_deadline()) {
        attack_worst_tets();
        ++result_.passes;
        if (progress) progress(result_);
      }
      if (result_.swaps == before || past_deadline()) break;
      if (result_.passes >= settings_.max_passes) {
        result_.pass_limit_hit = true;
        break;
      }
    }
    Swap3DResult out = result_;
    out.by_kind = kinds_.names();
    result_ = {};
    kinds_ = {};
    return out;
  }

  /// Delaunay, with recursion and skipping: how many faces a swap could fix (interior, in
  /// one region, off the model faces) are not locally Delaunay, though none of them found a
  /// swap on its last try. After swap_all, the faces no swap fixes. Otherwise 0.
  std::size_t faces_left_wanting() const { return wanting_; }

 private:
  // Whether the deadline has passed; noted in the result when it has. Asked between swaps, at
  // most once every kDeadlineChecks tries (a clock read is ~20 ns, a try ~200).
  static constexpr std::uint32_t kDeadlineChecks = 64;
  bool past_deadline() {
    if (!settings_.deadline) return false;
    if (!result_.deadline_hit && std::chrono::steady_clock::now() >= *settings_.deadline) result_.deadline_hit = true;
    return result_.deadline_hit;
  }
  bool deadline_due() { return settings_.deadline && ++deadline_countdown_ % kDeadlineChecks == 0 && past_deadline(); }

  using Star = EdgeStar<Vertex, Cell, Face>;

  // The view's dense numbering of vertices and of cells, where it has one (swap_view_3d.hpp).
  struct VertexIndex {
    const View* view;
    std::size_t operator()(Vertex x) const { return view->vertex_index(x); }
  };
  struct CellIndex {
    const View* view;
    std::size_t operator()(Cell c) const { return view->cell_index(c); }
  };
  using VertexIndexOf = std::conditional_t<DenselyNumbersVertices<View>, VertexIndex, NoDenseIndex>;
  using CellIndexOf = std::conditional_t<DenselyNumbersCells<View>, CellIndex, NoDenseIndex>;
  struct FaceIndex {
    const View* view;
    std::size_t operator()(Face f) const { return view->face_index(f); }
  };
  using FaceIndexOf = std::conditional_t<DenselyNumbersFaces<View>, FaceIndex, NoDenseIndex>;
  using Clock = TouchClock<Vertex, VertexIndexOf>;
  using Tick = typename Clock::Tick;
  static constexpr double kUnknownQuality = std::numeric_limits<double>::quiet_NaN();

  // The face (a, b, c) with d behind it in cells[0] and e in cells[1] (face_shape.hpp).
  struct Local {
    std::array<Vertex, 5> v;  // a b c d e
    std::array<Point, 5> p;
    std::array<Cell, 2> cells;
  };

  Point at(Vertex x) const { return view_.coords(x); }

  // Every face in scope in the view's order, each with its recursion. After the first
  // Delaunay sweep, only the faces wanting a swap when their turn comes (see below): the
  // others would find nothing.
  void sweep(const Progress& progress) {
    const bool only_wanting = tracks_wanting() && result_.passes > 0;
    if (only_wanting && wanting_ == 0) return;
    std::size_t visited = 0;
    const LargeVector<Face> faces = faces_in_order();
    make_memo_room(faces.size());
    if (tracks_gone()) gone_ = {};  // (false unless NamesFacesByVertices)
    for (Face f : faces) {
      if (deadline_due()) break;
      if ((!only_wanting || wants_.get(f)) && !tried_since_listed(f) && !gone_since_listed(f)) swap(f);
      if (progress && ++visited % kProgressFaces == 0) progress(result_);
    }
  }

  // A sweep without recursion over a view naming faces by their vertices notes the faces its
  // swaps delete (NamesFacesByVertices), so that one made again is not tried at its old
  // place in the list, as a dead handle is not. (With recursion a sweep is Delaunay's, whose
  // flips never make a deleted face again: each lowers the lifted triangulation.)
  bool tracks_gone() const { return NamesFacesByVertices<View> && !settings_.recursion; }
  bool gone_since_listed(Face f) const {
    if constexpr (NamesFacesByVertices<View>) {
      return tracks_gone() && gone_.contains(f);
    } else {
      return false;
    }
  }
  // The faces inside a cavity (on two of its old tets), about to be deleted.
  void note_gone(std::span<const Cell> old) {
    FixedVector<std::array<Face, 4>, kMaxStarRing> faces;  // a cavity has at most a star's tets
    for (Cell c : old) faces.push_back(view_.cell_faces(c));
    for (std::size_t i = 0; i < faces.size(); ++i) {
      for (Face f : faces[i]) {
        for (std::size_t j = i + 1; j < faces.size(); ++j) {
          if (index_in(faces[j], f) >= 0) gone_[f] = 1;
        }
      }
    }
  }

  // With recursion, a listed face whose key the view knows outlived (TellsOutlivedKeys: a tet
  // it had when listed is gone) was tried again after its last change, as a face of a new
  // tet (or lies inside a Delaunay flip's cavity, locally Delaunay by construction), or is
  // gone: trying it here would find what that try found. Skipping it changes nothing.
  bool tried_since_listed(Face f) const {
    if constexpr (TellsOutlivedKeys<View>) {
      return settings_.recursion && view_.key_outlived(f);
    } else {
      return false;
    }
  }

  // Every face in scope, worst first, until the queue is empty (see the file comment).
  void run_worst_first(const Progress& progress) {
    LargeVector<Face> faces = faces_in_order();
    if (!grid_) grid_ = block_grid_of(faces);
    WorstFirstQueue<Face> queue;
    const struct Unhold {
      Swapper3D* s;
      ~Unhold() { s->held_queue_ = nullptr; }  // however the pass ends
    } unhold{this};
    make_memo_room(faces.size());
    start_pass(queue, std::move(faces));
    std::size_t visited = 0;
    push_ticks_.clear();
    while (!queue.empty()) {
      if (deadline_due()) break;
      prefetch_ahead(queue);
      const auto entry = queue.pop();
      const Face f = entry.face;
      // Unchanged faces first: the cheaper test, and such a face is never stale.
      if (outlived(entry) || !worth_trying(f) || is_stale(entry)) continue;
      pending_.clear();
      if (attempt(f)) {
        push_ticks_.push_back({clock_.now(), queue.pushes()});
        for (Face g : pending_) queue.push(block_of(g), worst_next_to(g), g);
      }
      if (progress && ++visited % kProgressFaces == 0) progress(result_);
    }
    pending_.clear();
    touched_complete_ = held_queue_ != nullptr;  // the whole pass, holding faces back
  }

  // An entry is stale when a fresher one of its face exists: one of the face's tets was made
  // after the entry was pushed (every face of a new tet is pushed again), which its key
  // mostly shows. Asked of the tets' births, not of the face's handle, so that a face gone
  // and made again (the same vertices) is told the same way by every view: by a handle that
  // died, or by a key (its vertices) that lives again.
  bool is_stale(const typename WorstFirstQueue<Face>::Entry& e) {
    const auto cells = view_.face_cells(e.face);
    if (worst_of(cells) != e.key) return true;
    if (!tracks_births()) return false;
    const Tick pushed_at = e.pushed == WorstFirstQueue<Face>::kStarting ? pass_start_ : tick_of_push(e.pushed);
    for (Cell c : cells) {
      if (view_.is_cell(c) && born_.get(c) > pushed_at) return true;
    }
    return false;
  }
  // An entry whose key the view knows outlived (TellsOutlivedKeys): stale, as is_stale
  // would find after looking the face up. Every key queued was made from a live tet of its
  // face (a starting face's at the pass's start; a pushed face is a face of a tet the
  // attempt just made, and an attempt makes at most one swap): that tet gone, the face's tet
  // there is newer than the entry.
  bool outlived(const typename WorstFirstQueue<Face>::Entry& e) const {
    if constexpr (TellsOutlivedKeys<View>) {
      return tracks_births() && view_.key_outlived(e.face);
    } else {
      return false;
    }
  }
  // The tick at which the pass's push number `pushed` was made (push_ticks_: each swap's
  // tick and its first push).
  Tick tick_of_push(std::uint32_t pushed) const {
    const auto after = std::upper_bound(push_ticks_.begin(), push_ticks_.end(), pushed,
                                        [](std::uint32_t p, const std::pair<Tick, std::uint32_t>& t) { return p < t.second; });
    return std::prev(after)->first;
  }

  // ---- Delaunay: the faces left wanting a swap -----------------------------------------------
  // A face whose last try found it locally Delaunay (e not strictly inside the circumsphere
  // of a, b, c, d) stays so while its two tets stay: only its five points decide. With
  // recursion, every face of a new tet is tried again before the sweep goes on (record: all
  // but the inner faces of a 2-3 or 3-2 flip, locally Delaunay by construction). So after a
  // sweep, trying a face not wanting a swap finds nothing (nor changes anything but the
  // face's last failure); once no face is left wanting, another sweep would swap nothing.
  //
  // Invariant: wants_[f] is 1 exactly for the live faces tried since their tets last
  // changed whose last try found them not locally Delaunay (whether or not a swap followed: a
  // face may outlive a swap it tried), and wanting_ counts them. touch_cavity clears the
  // faces of a cavity's tets: those that go, and those whose tets change (tried again).
  bool tracks_wanting() const { return is_delaunay_criterion() && settings_.recursion && settings_.skip_unchanged; }

  void note_wanting(Face f, bool wants) {
    const bool wanted = wants_.get(f) != 0;
    if (wants == wanted) return;
    wants_.set(f, wants ? 1 : 0);
    if (wants) {
      ++wanting_;
    } else {
      --wanting_;
    }
  }

  // ---- holding back the faces that cannot be tried ------------------------------------------
  // A face unchanged since it last failed when a pass starts stays so, and is dropped when
  // popped, unless a swap touches one of its vertices before its turn. So such a face is
  // held back from the queue, and revived (queued at the place it would have had) when a
  // swap first touches a vertex of one of the cells it bounds: every face of every cell
  // around each vertex of the cavity, before the cavity's tets go. Until then its tets are
  // those of the pass's start, so its key is what it would have been. The queue then pops
  // exactly what it would have popped, less faces that would have been dropped.
  //
  // Invariant: held_[f] is 1 exactly for the live faces held back in this pass and not yet
  // revived (a face goes only with a cavity, whose vertices revive it first).
  static constexpr bool kCanHold = DenselyNumbersFaces<View> && EnumeratesCellsAround<View>;

  void start_pass(WorstFirstQueue<Face>& queue, LargeVector<Face> faces) {
    const auto key_of = [&](Face f) { return worst_next_to(f); };
    const auto block_of_face = [&](Face f) { return block_of(f); };
    pass_start_ = clock_.now();
    if (!kCanHold || !settings_.skip_unchanged) {
      return queue.start(faces, grid_->blocks(), block_of_face, key_of);
    }
    const std::vector<Vertex> touched = std::exchange(touched_, {});
    const bool by_touched = touched_complete_ && touched.size() * kFacesPerTouchedVertex < faces.size();
    touched_complete_ = false;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const Face f = faces[i];
      start_order_.set(f, static_cast<std::uint32_t>(i));
      const bool hold = by_touched ? failed_before(f) : unchanged_since_last_try(f);
      held_.set(f, hold ? 1 : 0);
      if (!hold) faces[kept++] = f;
    }
    faces.resize(kept);
    if constexpr (kCanHold) {
      if (by_touched) release_touched(faces, touched);
    }
    queue.start(faces, grid_->blocks(), block_of_face, key_of,
                [this](Face f) { return start_order_.get(f); });
    held_queue_ = &queue;
  }

  // A pass after a whole pass that held faces back knows every vertex touched since that pass
  // began (touched_). When they are few, it holds a face that failed before unless a vertex of
  // it is among them, which spares looking at every face's vertices. The same faces are held
  // as by unchanged_since_last_try: a vertex touched after a face's last failure was touched
  // in the last pass, since a face touched before that pass began was tried in it (or its
  // tets were replaced, or it swapped: a cavity holding its vertices).
  static constexpr std::size_t kFacesPerTouchedVertex = 32;  // about the faces of the tets around a vertex

  // by_touched's second step: of the faces held for having failed before, those with a
  // vertex touched since are not unchanged; they join `kept` (in start order) in theirs.
  void release_touched(LargeVector<Face>& kept, const std::vector<Vertex>& touched) {
    std::vector<Face> late;
    for (Vertex x : touched) {
      view_.for_each_cell_around(x, [&](Cell c) {
        for (Face g : view_.cell_faces(c)) {
          if (!held_.get(g) || unchanged_since_last_try(g)) continue;
          held_.set(g, 0);
          late.push_back(g);
        }
      });
    }
    const auto by_start_order = [this](Face a, Face b) { return start_order_.get(a) < start_order_.get(b); };
    std::sort(late.begin(), late.end(), by_start_order);
    LargeVector<Face> merged;
    merged.reserve(kept.size() + late.size());
    std::merge(kept.begin(), kept.end(), late.begin(), late.end(), std::back_inserter(merged), by_start_order);
    kept = std::move(merged);
  }

  // Called for each vertex of a cavity before the cavity's tets go; the first time in a pass,
  // it notes the vertex touched.
  void revive_around(Vertex x) {
    if (!held_queue_ || clock_.touched_after(x, pass_start_)) return;  // none held here since then
    touched_.push_back(x);
    if constexpr (kCanHold) {
      view_.for_each_cell_around(x, [&](Cell c) {
        for (Face g : view_.cell_faces(c)) {
          if (!held_.get(g)) continue;
          held_.set(g, 0);
          const double key = worst_next_to(g);
          const std::uint32_t order = start_order_.get(g);
          const std::uint32_t block = block_of(g);
          if (held_queue_->still_to_come(block, key, order)) held_queue_->revive(block, key, order, g);
        }
      });
    }
  }

  // Worst-first order is no order in memory, so each pop would wait for the face's data.
  // What a pop reads is fetched ahead, in three steps kPrefetchStep pops apart, each step
  // reading only what the one before fetched: the face (liveness, its cells, its last
  // failure), then its cells (handles, vertices, faces), then their qualities and vertices
  // (stamps, coordinates). A hint only: nothing it reads decides anything.
  static constexpr std::size_t kPrefetchStep = 8;
  void prefetch_ahead(const WorstFirstQueue<Face>& queue) const {
    if constexpr (PrefetchesAhead<View>) {
      if (const Face* f = queue.upcoming(3 * kPrefetchStep)) {
        view_.prefetch_face(*f);
        last_failure_.prefetch(*f);
      }
      if (const Face* f = queue.upcoming(2 * kPrefetchStep); f && view_.is_live(*f)) view_.prefetch_cells_of(*f);
      if (const Face* f = queue.upcoming(kPrefetchStep); f && view_.is_live(*f)) {
        for (Cell c : view_.face_cells(*f)) {
          if (!view_.is_cell(c)) continue;
          quality_.prefetch(c);
          born_.prefetch(c);
          for (Vertex x : view_.cell_vertices(c)) {
            clock_.prefetch(x);
            view_.prefetch_vertex(x);
          }
        }
      }
    }
  }

  // ---- blocks (block_grid.hpp) ---------------------------------------------------------------
  // The box of the vertices of the tets next to the faces, cut into blocks (Swap3DSettings).
  // Vertices never move, so it serves every pass.
  BlockGrid block_grid_of(std::span<const Face> faces) const {
    const std::uint32_t n =
        BlockGrid::blocks_per_axis(faces.size(), settings_.faces_per_block, settings_.blocked_from_faces);
    if (n == 1) return BlockGrid();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    Point lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
    for (Face f : faces) {
      for (Vertex x : view_.cell_vertices(a_cell_of(f))) {
        const Point p = at(x);
        for (std::size_t a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], p[a]);
          hi[a] = std::max(hi[a], p[a]);
        }
      }
    }
    return BlockGrid(lo, hi, n);
  }

  // The in-scope faces in the order of their vertex tuples (vertex_tuple_order.hpp): the
  // order of a pass, from the mesh alone.
  LargeVector<Face> faces_in_order() const {
    return sorted_by_vertex_tuple<3>(view_.faces_in_scope(), [&](Face f) {
      const auto v = vertices_of(f, [&] { return a_cell_of(f); });
      return rising<3>({view_.input_order(v[0]), view_.input_order(v[1]), view_.input_order(v[2])});
    });
  }

  Cell a_cell_of(Face f) const {
    const auto cells = view_.face_cells(f);
    return view_.is_cell(cells[0]) ? cells[0] : cells[1];
  }

  // The face's block: that of its three vertices (a face's vertices never change).
  std::uint32_t block_of(Face f) const {
    if (grid_->blocks() == 1) return 0;
    const auto v = vertices_of(f, [&] { return a_cell_of(f); });
    return grid_->block_of(at(v[0]), at(v[1]), at(v[2]));
  }

  // The face's vertices, in no particular order. cell_of() gives a cell of f; it is called
  // only for a view that does not list them (in the paper's call pattern, it is a call).
  template <typename CellOf>
  std::array<Vertex, 3> vertices_of(Face f, CellOf cell_of) const {
    if constexpr (ListsFaceVertices<View>) {
      return view_.face_vertices(f);
    } else {
      const Cell c = cell_of();
      const auto v = view_.cell_vertices(c);
      const int opposite = index_in(view_.cell_faces(c), f);
      std::array<Vertex, 3> out{};
      for (int j = 0, k = 0; j < 4; ++j) {
        if (j != opposite) out[static_cast<std::size_t>(k++)] = v[static_cast<std::size_t>(j)];
      }
      return out;
    }
  }

  // The worst quality of the face's tets (one or two).
  double worst_next_to(Face f) { return worst_of(view_.face_cells(f)); }
  double worst_of(const std::array<Cell, 2>& cells) {
    double worst = std::numeric_limits<double>::infinity();
    for (Cell c : cells) {
      if (view_.is_cell(c)) worst = std::min(worst, quality_of(c));
    }
    return worst;
  }

  // A live tet's quality never changes (vertices never move), so it is computed once and
  // kept until the tet is replaced.
  double quality_of(Cell c) {
    if (const double known = quality_.get(c); !std::isnan(known)) return known;
    const auto v = view_.cell_vertices(c);
    const double q = tet_quality(settings_.choice, at(v[0]), at(v[1]), at(v[2]), at(v[3]));
    quality_.set(c, q);
    return q;
  }

  std::size_t drain_pending() {
    std::size_t swaps = 0;
    while (!pending_.empty()) {
      const Face f = pending_.back();
      pending_.pop_back();
      swaps += try_face(f);
    }
    return swaps;
  }

  // The face as the mesh alone names it, whatever the view's order of its cells and of their
  // vertices: a b c its vertices in input order, cells[0] the side where (a, b, c, d) is
  // positive, d its fourth vertex, e that of cells[1].
  std::optional<Local> local_of(Face f) const {
    const auto cells = view_.face_cells(f);
    if (!view_.is_cell(cells[0]) || !view_.is_cell(cells[1])) return std::nullopt;
    if (view_.model_dim(view_.face_model(f)) != 3) return std::nullopt;  // on a model face
    if (view_.cell_region(cells[0]) != view_.cell_region(cells[1])) return std::nullopt;
    const auto cv = view_.cell_vertices(cells[0]);
    const int i = index_in(view_.cell_faces(cells[0]), f);
    Local l;
    l.cells = cells;
    int k = 0;
    for (int j = 0; j < 4; ++j) {
      if (j != i) l.v[static_cast<std::size_t>(k++)] = cv[static_cast<std::size_t>(j)];
    }
    l.v[3] = cv[static_cast<std::size_t>(i)];
    // (a, b, c, d) so far is cells[0]'s order with d moved from place i to the end: 3 - i
    // transpositions. Sorting a b c by input order adds one per exchange.
    int transpositions = 3 - i;
    std::array<std::uint32_t, 3> order{view_.input_order(l.v[0]), view_.input_order(l.v[1]),
                                       view_.input_order(l.v[2])};
    const auto exchange = [&](std::size_t x, std::size_t y) {
      if (order[x] < order[y]) return;
      std::swap(order[x], order[y]);
      std::swap(l.v[x], l.v[y]);
      ++transpositions;
    };
    exchange(0, 1);
    exchange(1, 2);
    exchange(0, 1);
    for (Vertex x : view_.cell_vertices(cells[1])) {
      if (index_in(std::array<Vertex, 3>{l.v[0], l.v[1], l.v[2]}, x) < 0) l.v[4] = x;
    }
    // cells[0] is positive in its own order, so (a, b, c, d) is positive exactly when it is an
    // even permutation of it; otherwise (a, b, c, e) is (d and e lie on either side of abc).
    if (transpositions % 2 != 0) {
      std::swap(l.v[3], l.v[4]);
      std::swap(l.cells[0], l.cells[1]);
    }
    for (int j = 0; j < 5; ++j) l.p[static_cast<std::size_t>(j)] = at(l.v[static_cast<std::size_t>(j)]);
    return l;
  }

  bool is_delaunay_criterion() const { return settings_.choice.criterion == Criterion::delaunay; }

  std::size_t try_face(Face f) { return worth_trying(f) ? attempt(f) : 0; }

  // Live, in scope, and not unchanged since it last failed.
  bool worth_trying(Face f) {
    return view_.is_live(f) && view_.in_scope(f) && !unchanged_since_last_try(f) && next_to_a_bad_tet(f);
  }

  // With only_below_sine, whether a tet of the face is bad; otherwise true.
  bool next_to_a_bad_tet(Face f) {
    if (!settings_.only_below_sine) return true;
    for (Cell c : view_.face_cells(f)) {
      if (view_.is_cell(c) && min_sine_below(c, *settings_.only_below_sine)) return true;
    }
    return false;
  }

  // Tries f (worth_trying) and remembers a failure, and whether f's two tets alone decided it.
  std::size_t attempt(Face f) {
    const std::size_t swapped = try_face_now(f);
    if (!swapped && settings_.skip_unchanged) {
      last_failure_.set(f, failure_mark(clock_.now(), tracks_births() && decided_by_its_tets_));
    }
    return swapped;
  }

  // Swaps f if it should be; when it is not swapped, decided_by_its_tets_ says whether only
  // f's two tets (and their vertices) were looked at, and no tets around an edge (a star).
  std::size_t try_face_now(Face f) {
    decided_by_its_tets_ = false;
    const auto local = local_of(f);
    if (!local) return refused_by_its_tets();
    const Local& l = *local;
    if (is_delaunay_criterion()) {
      const bool wants = geom::insphere(l.p[0].data(), l.p[1].data(), l.p[2].data(), l.p[3].data(), l.p[4].data()) > 0;
      if (tracks_wanting()) note_wanting(f, wants);  // before a swap: its cavity clears f if f goes
      if (!wants) return refused_by_its_tets();  // locally Delaunay (ties included): nothing to do
    }
    const FaceGeometry g = classify_face(l.p[0], l.p[1], l.p[2], l.p[3], l.p[4]);
    std::size_t swapped = 0;
    switch (g.shape) {
      case FaceShape::crosses_inside: swapped = try_2_3(l); break;
      case FaceShape::beyond_edge: swapped = try_beyond_edge(l, g.edge); break;
      case FaceShape::coplanar_with_edge: swapped = try_coplanar_edge(l, g.edge); break;
      case FaceShape::unswappable: break;
    }
    if (swapped) return swapped;
    const BoundaryOpposites opposite = boundary_edge_swaps() ? boundary_opposites(l.cells) : BoundaryOpposites{};
    if (opposite.count > 0) return try_boundary_edges_of(l, opposite);
    const bool read_a_star = g.shape == FaceShape::beyond_edge || g.shape == FaceShape::coplanar_with_edge;
    return read_a_star ? 0 : refused_by_its_tets();
  }

  std::size_t refused_by_its_tets() {
    decided_by_its_tets_ = true;
    return 0;
  }

  // Whether f is exactly as it was when it last failed (TouchClock; never tried: false).
  // Everything try_face reads (the face's two tets, the tets around its edges, their faces)
  // is a tet holding a vertex of f or a face of one; a swap changing any of them has that
  // vertex in its cavity, so it is stamped (TouchClock). A face made since is stamped too.
  // A failure decided by f's two tets alone (decided_by_its_tets_: a 2-3 or no swap at all,
  // decided by the five points) stands while those tets do: while neither side of f holds a
  // tet born since (born_). A face made since has one.
  bool unchanged_since_last_try(Face f) const {
    const auto last = last_try(f);
    if (!last) return false;
    if (last->on_its_tets && tets_born_by(last->cells, last->failed)) return true;
    for (Vertex x : vertices_of(f, [&] { return last->cells[0]; })) {
      if (clock_.touched_after(x, last->failed)) return false;
    }
    return true;
  }

  // Whether born_ holds when each tet was made. Not for Delaunay: its recursion tries the
  // faces of each new tet at once, which have that tet beside them, and its later sweeps few
  // faces; noting the births cost it more than they spared (~5% on a 944,784-tet grid).
  bool tracks_births() const { return !is_delaunay_criterion(); }

  // Whether each tet among a face's cells was made at tick `tick` or before (the first tets:
  // at 0). Asked only of a failure marked on_its_tets, which only a run noting births marks.
  bool tets_born_by(const std::array<Cell, 2>& cells, Tick tick) const {
    for (Cell c : cells) {
      if (view_.is_cell(c) && born_.get(c) > tick) return false;
    }
    return true;
  }

  // unchanged_since_last_try, but for its vertices: f failed before and has a tet to look at.
  bool failed_before(Face f) const { return last_try(f).has_value(); }

  // When f last failed, and its cells (the first a tet, to find its vertices by); none if it
  // never failed (or skipping is off) or its first side has no tet (on the boundary:
  // local_of refuses it).
  struct LastTry {
    Tick failed;
    bool on_its_tets;  // the attempt read only f's two tets
    std::array<Cell, 2> cells;
  };
  std::optional<LastTry> last_try(Face f) const {
    const Tick mark = settings_.skip_unchanged ? last_failure_.get(f) : 0;
    if (mark == 0) return std::nullopt;
    const auto cells = view_.face_cells(f);
    if (!view_.is_cell(cells[0])) return std::nullopt;
    return LastTry{mark >> 1, (mark & 1) != 0, cells};
  }

  // last_failure_'s value: the tick of the failure (at least 1) and, in its lowest bit,
  // whether the attempt read only the face's two tets; 0 for none.
  // (A tick is at most TouchClock::kLastTick, so the mark fits in a Tick.)
  static Tick failure_mark(Tick failed, bool on_its_tets) { return failed << 1 | (on_its_tets ? 1 : 0); }

  // A new tick, and every vertex of the cavity stamped with it (before its tets go), after
  // reviving the faces held back around it; the faces of its tets no longer wanting a swap.
  void touch_cavity(std::span<const Cell> old) {
    clock_.tick();
    if constexpr (NamesFacesByVertices<View>) {
      if (tracks_gone()) note_gone(old);
    }
    for (Cell c : old) {
      if (tracks_wanting()) {
        for (Face g : view_.cell_faces(c)) note_wanting(g, false);
      }
      for (Vertex x : view_.cell_vertices(c)) {
        revive_around(x);
        clock_.touch(x);
      }
    }
  }

  // The boundary faces of the two cells of a face, each named by its cell's vertex opposite
  // it. An edge (s, n) of the shared face is an edge of both cells, so it lies on the boundary
  // face opposite x exactly when x is neither s nor n.
  struct BoundaryOpposites {
    std::array<Vertex, 8> opposite{};
    std::size_t count = 0;
    bool has_face_on(Vertex s, Vertex n) const {
      for (std::size_t i = 0; i < count; ++i) {
        if (!(opposite[i] == s) && !(opposite[i] == n)) return true;
      }
      return false;
    }
  };

  // A flat boundary edge is never the edge a face's shape points at (its tets span a half
  // space), so the face's edges that lie on a boundary face of its cells are tried on their
  // own, when boundary_edge_swaps() and the caller found such a face (opposite).
  bool boundary_edge_swaps() const {
    return settings_.boundary_mutable && !is_delaunay_criterion() && settings_.edge_swapping;
  }

  std::size_t try_boundary_edges_of(const Local& l, const BoundaryOpposites& opposite) {
    for (int k = 0; k < 3; ++k) {
      const auto [s, n] = edge_of(l, k);
      if (!opposite.has_face_on(s, n)) continue;
      const auto star = star_of(s, n, l.cells[0]);
      if (star && !star->closed && star->cells.size() > 2 && try_boundary_edge_swap(*star)) return 1;
    }
    return 0;
  }

  BoundaryOpposites boundary_opposites(const std::array<Cell, 2>& cells) const {
    BoundaryOpposites out;
    for (Cell c : cells) {
      const auto v = view_.cell_vertices(c);
      const auto faces = view_.cell_faces(c);
      for (std::size_t i = 0; i < 4; ++i) {
        if (view_.model_dim(view_.face_model(faces[i])) != 2) continue;
        const auto sides = view_.face_cells(faces[i]);
        if (!view_.is_cell(sides[0]) || !view_.is_cell(sides[1])) out.opposite[out.count++] = v[i];
      }
    }
    return out;
  }

  // 2-3: the new edge (e, d) with the ring a b c around it (edge_star.hpp, s = e, n = d).
  // The new tets are positive: (e, d, a, b) is an even permutation of (a, b, e, d), which
  // classify_face found positive for crosses_inside, and so on around the ring.
  std::size_t try_2_3(const Local& l) {
    const std::array<std::array<Vertex, 4>, 3> next{{
        {l.v[4], l.v[3], l.v[0], l.v[1]}, {l.v[4], l.v[3], l.v[1], l.v[2]}, {l.v[4], l.v[3], l.v[2], l.v[0]}}};
    return apply(l.cells, next, SwapKind::two_three, {}, NewTets::known_positive);
  }

  std::pair<Vertex, Vertex> edge_of(const Local& l, int k) const {
    return {l.v[static_cast<std::size_t>(k)], l.v[static_cast<std::size_t>((k + 1) % 3)]};
  }

  // The swaps of the edge (s, n) a face points beyond. Their outcome depends on the tets
  // around the edge alone (the star), so a failure stands until an end of the edge is
  // touched (EdgeMemo), or while every tet of the star was made by then: a later tet around
  // the edge would be one of them (star_born_by). Only the ends are looked at before the star.
  std::size_t try_beyond_edge(const Local& l, int k) {
    const auto [s, n] = edge_of(l, k);
    const Tick failed = edge_failure(beyond_edge_failures_, s, n);
    if (failed > 0 && ends_untouched_since(s, n, failed)) return 0;
    const auto star = star_of(s, n, l.cells[0]);
    if (star && failed > 0 && star_born_by(*star, failed)) return 0;
    const std::size_t swapped = star ? try_beyond_edge_star(*star) : 0;
    if (!swapped) remember_failure(beyond_edge_failures_, s, n);
    return swapped;
  }

  // When the swaps of the edge (s, n) last failed, in memo (0: never, or skipping is off).
  // The memo names an edge by its ends' input places, so that what it forgets (a memo, not
  // a record) depends on the mesh alone, never on a database's handles.
  Tick edge_failure(const EdgeMemo<std::uint32_t, Tick>& memo, Vertex s, Vertex n) const {
    return settings_.skip_unchanged ? memo.last_failure(view_.input_order(s), view_.input_order(n)) : 0;
  }
  void remember_failure(EdgeMemo<std::uint32_t, Tick>& memo, Vertex s, Vertex n) {
    memo.failed(view_.input_order(s), view_.input_order(n), clock_.now());
  }

  bool ends_untouched_since(Vertex s, Vertex n, Tick tick) const {
    return !clock_.touched_after(s, tick) && !clock_.touched_after(n, tick);
  }

  // Whether every tet around the edge was made at `tick` or before: those tets were then
  // around it too, and as they fill the space around it, there were no others.
  bool star_born_by(const Star& star, Tick tick) const {
    if (!tracks_births()) return false;
    for (Cell c : star.cells) {
      if (born_.get(c) > tick) return false;
    }
    return true;
  }

  // About one edge for every two faces (a tet mesh has ~2 faces and ~1.2 edges per tet).
  void make_memo_room(std::size_t faces) {
    beyond_edge_failures_.reserve(faces / 2);
    ring_failures_.reserve(faces / 2);
  }

  std::size_t try_beyond_edge_star(const Star& star) {
    if (!star.closed) return try_boundary_edge_swap(star);
    if (!uniform(star)) return 0;
    if (star.cells.size() == 3) return apply_ring(star, kWholeTriangle, SwapKind::three_two, {});
    if (is_delaunay_criterion() || !settings_.edge_swapping) return 0;
    return try_edge_swap(star);
  }

  std::size_t try_coplanar_edge(const Local& l, int k) {
    const auto [s, n] = edge_of(l, k);
    const auto star = star_of(s, n, l.cells[0]);
    if (!star) return 0;
    if (!star->closed) return star->cells.size() == 2 ? try_2_2(*star) : try_boundary_edge_swap(*star);
    if (!uniform(*star)) return 0;
    if (star->cells.size() == 4) return try_4_4(l, *star);
    if (is_delaunay_criterion() || !settings_.edge_swapping) return 0;
    return try_edge_swap(*star);
  }

  // 4-4: of the ring's two diagonals, the one joining d and e (coplanar with the edge).
  std::size_t try_4_4(const Local& l, const Star& star) {
    const int d = index_in(star.ring, l.v[3]), e = index_in(star.ring, l.v[4]);
    if (d < 0 || e < 0 || (d + 2) % 4 != e) return 0;
    std::array<std::array<int, 3>, 2> triangles{};
    std::size_t made = 0;
    for (int other = 0; other < 4; ++other) {
      if (other == d || other == e) continue;
      std::array<int, 3> t{d, e, other};
      std::sort(t.begin(), t.end());
      triangles[made++] = t;
    }
    return apply_ring(star, triangles, SwapKind::four_four, {});
  }

  // 2-2: the boundary edge (s, n) in the two tets of this face; the two boundary faces
  // (s, n, d) and (s, n, e) coplanar, on one model face, become (d, e, s) and (d, e, n).
  std::size_t try_2_2(const Star& star) {
    if (star.cells.size() != 2) return 0;
    const auto boundary = reconnectable_boundary(star);
    return boundary ? apply_ring(star, kWholeTriangle, SwapKind::two_two, *boundary) : 0;
  }

  // A boundary edge (s, n) of N tets whose two boundary faces (s, n, r_0), (s, n, r_N) are
  // coplanar on one model face: the open ring r_0 .. r_N triangulated, 2(N-1) tets; the
  // boundary faces become (r_0, r_N, s) and (r_0, r_N, n) on the same model face.
  std::size_t try_boundary_edge_swap(const Star& star) {
    if (is_delaunay_criterion() || !settings_.edge_swapping) return 0;
    const auto boundary = reconnectable_boundary(star);
    return boundary ? try_ring_swap(star, SwapKind::boundary_edge, *boundary) : 0;
  }

  // The model face of an open star's two boundary faces when the boundary is mutable and the
  // star may reconnect them: both on that one model face and coplanar with the edge, every
  // other face around the edge inside one region.
  std::optional<Model> reconnectable_boundary(const Star& star) const {
    if (!settings_.boundary_mutable) return std::nullopt;
    const Model first = view_.face_model(star.ring_faces.front()), last = view_.face_model(star.ring_faces.back());
    if (!(first == last) || view_.model_dim(first) != 2) return std::nullopt;
    for (std::size_t i = 1; i + 1 < star.ring_faces.size(); ++i) {
      if (view_.model_dim(view_.face_model(star.ring_faces[i])) != 3) return std::nullopt;
    }
    for (Cell c : star.cells) {
      if (!(view_.cell_region(c) == view_.cell_region(star.cells[0]))) return std::nullopt;
    }
    const int side = geom::orient3d(at(star.s).data(), at(star.n).data(), at(star.ring.front()).data(),
                                    at(star.ring.back()).data());
    return side == 0 ? std::optional<Model>(first) : std::nullopt;
  }

  std::size_t try_edge_swap(const Star& star) { return try_ring_swap(star, SwapKind::edge, {}); }

  // The best triangulation of the star's ring (edge_ring.hpp), applied if it improves. The
  // outcome depends on the star alone (its kind and boundary follow from it), so a failure
  // stands as try_beyond_edge's does.
  std::size_t try_ring_swap(const Star& star, SwapKind kind, Model boundary) {
    const Tick failed = edge_failure(ring_failures_, star.s, star.n);
    if (failed > 0 && (ends_untouched_since(star.s, star.n, failed) || star_born_by(star, failed))) return 0;
    const std::size_t swapped = try_ring_swap_now(star, kind, boundary);
    if (!swapped) remember_failure(ring_failures_, star.s, star.n);
    return swapped;
  }

  std::size_t try_ring_swap_now(const Star& star, SwapKind kind, Model boundary) {
    if (static_cast<int>(star.cells.size()) > settings_.max_edge_ring) return 0;
    const auto found = ring_candidate(star, kind, boundary);
    return found ? apply_candidate(*found) : 0;
  }

  // A swap found and not yet made: old tets, new ones, and the worst new quality (which
  // beats the old tets' worst).
  static constexpr std::size_t kMaxRemovedFaces = 16;
  static constexpr std::size_t kMaxCavity = std::max(kMaxStarRing, 2 * kMaxRemovedFaces);
  struct Candidate {
    FixedVector<Cell, kMaxCavity> old;
    RingTets<Vertex> next;
    SwapKind kind;
    Model boundary;
    double worst;
  };
  std::size_t apply_candidate(const Candidate& c) {
    return apply(std::span<const Cell>(c.old), std::span<const std::array<Vertex, 4>>(c.next), c.kind, c.boundary,
                 NewTets::known_positive, c.worst);
  }

  // The best triangulation of the star's ring (edge_ring.hpp), if it improves.
  std::optional<Candidate> ring_candidate(const Star& star, SwapKind kind, Model boundary) {
    const int n = static_cast<int>(star.ring.size());
    if (n < 3) return std::nullopt;
    FixedVector<Point, kMaxStarRing> ring;
    for (Vertex x : star.ring) ring.push_back(at(x));
    // Only a triangulation that improves on the old tets is of use: the answer, if any, does.
    const auto best = best_ring_triangulation(at(star.s), at(star.n), ring, quality_function(),
                                              n <= 7 ? RingMethod::table : RingMethod::dynamic_programming,
                                              improvement_threshold(worst_of_cells(star.cells)));
    if (!best) return std::nullopt;
    // best_ring_triangulation made every new tet strictly positive, and beat the old worst.
    Candidate out{{}, ring_tets(star.s, star.n, std::span<const Vertex>(star.ring), best->triangles), kind, boundary,
                  best->worst};
    for (Cell c : star.cells) out.old.push_back(c);
    return out;
  }

  // The criterion's tet quality, for the searches over configurations (edge_ring.hpp,
  // face_removal.hpp).
  TetQuality quality_function() const {
    return [choice = settings_.choice](const Point& a, const Point& b, const Point& c, const Point& d) {
      return tet_quality(choice, a, b, c, d);
    };
  }

  double worst_of_cells(std::span<const Cell> cells) {
    double worst = std::numeric_limits<double>::infinity();
    for (Cell c : cells) worst = std::min(worst, quality_of(c));
    return worst;
  }

  std::size_t apply_ring(const Star& star, std::span<const std::array<int, 3>> triangles, SwapKind kind,
                         Model boundary) {
    return apply(star.cells, ring_tets(star.s, star.n, std::span<const Vertex>(star.ring), triangles), kind,
                 boundary, NewTets::to_check);
  }

  // Whether apply must check that the new tets are strictly positive, or the caller has.
  enum class NewTets { to_check, known_positive };
  static constexpr std::array<std::array<int, 3>, 1> kWholeTriangle{{{0, 1, 2}}};  // a ring of 3

  // Replaces old by next if every new tet is strictly positive and, for the quality
  // criteria, the worst tet improves; next_worst, when the caller knows it, is the worst
  // quality of next, already known to improve on old's (the ring search was told to beat it).
  std::size_t apply(std::span<const Cell> old, std::span<const std::array<Vertex, 4>> next, SwapKind kind,
                    Model boundary, NewTets check, std::optional<double> next_worst = std::nullopt) {
    FixedVector<std::array<Point, 4>, RingTets<Vertex>::capacity()> points;
    for (const auto& t : next) {
      points.push_back({at(t[0]), at(t[1]), at(t[2]), at(t[3])});
      const auto& q = points.back();
      if (check == NewTets::to_check && geom::orient3d(q[0].data(), q[1].data(), q[2].data(), q[3].data()) <= 0) {
        return 0;
      }
    }
    if (is_delaunay_criterion()) {
      touch_cavity(old);
      record(old, view_.replace_cells(old, next, boundary), kind);
      return 1;
    }
    if (!next_worst) {
      next_worst = worst_quality(settings_.choice, std::span<const std::array<Point, 4>>(points));
      if (!improves(worst_of_cells(old), *next_worst)) return 0;
    }
    touch_cavity(old);
    for (Cell c : old) quality_.clear(c);
    const std::vector<Cell> made = view_.replace_cells(old, next, boundary);
    for (std::size_t i = 0; i < made.size(); ++i) {
      const auto& p = points[i];
      quality_.set(made[i], tet_quality(settings_.choice, p[0], p[1], p[2], p[3]));
    }
    record(old, made, kind);
    return 1;
  }

  // Counts a swap, notes its new tets born now, and queues their faces.
  void record(std::span<const Cell> old, const std::vector<Cell>& made, SwapKind kind) {
    if (tracks_births()) {
      for (Cell c : made) born_.set(c, clock_.now());
    }
    const bool outer_only = settings_.skip_unchanged && is_delaunay_criterion() &&
                            (kind == SwapKind::two_three || kind == SwapKind::three_two);
    for (Cell c : made) {
      for (Face f : view_.cell_faces(c)) {
        if (!outer_only || !between_new_cells(f, made)) pending_.push_back(f);
      }
    }
    kinds_.count(kind, old.size());
    if (attacking_) {  // made_ keeps live tets only: an id of a gone tet may come back as another
      std::erase_if(made_, [&](Cell c) { return std::find(old.begin(), old.end(), c) != old.end(); });
      made_.insert(made_.end(), made.begin(), made.end());
    }
    ++result_.swaps;
    result_.flips += flips_of(kind, old.size());
  }

  // A face inside the cavity of a Delaunay 2-3 or 3-2 flip is locally Delaunay: of the two
  // triangulations of the five points exactly one is Delaunay (they are not cospherical, as
  // the flip was strict), and the flip chose it. Trying such a face would find nothing, so
  // only the cavity's outer faces are queued.
  bool between_new_cells(Face f, const std::vector<Cell>& made) const {
    const auto sides = view_.face_cells(f);
    const auto is_new = [&](Cell c) { return std::find(made.begin(), made.end(), c) != made.end(); };
    return view_.is_cell(sides[0]) && view_.is_cell(sides[1]) && is_new(sides[0]) && is_new(sides[1]);
  }

  // Every tet around the edge in one region and no face around it on a model face.
  bool uniform(const Star& star) const {
    for (Cell c : star.cells) {
      if (!(view_.cell_region(c) == view_.cell_region(star.cells[0]))) return false;
    }
    for (Face f : star.ring_faces) {
      if (view_.model_dim(view_.face_model(f)) != 3) return false;
    }
    return true;
  }

  std::optional<Star> star_of(Vertex s, Vertex n, Cell start) const {
    return edge_star(view_, s, n, start, largest_useful_ring());
  }

  // The longest ring any swap here could use: Delaunay swaps edges of 3 tets (3-2) and 4
  // (4-4) or boundary edges of 2 (2-2, a ring of 3); the quality criteria also edges of up to
  // max_edge_ring tets (a closed ring of that many vertices, an open one of one more).
  std::size_t largest_useful_ring() const {
    if (is_delaunay_criterion()) return 4;
    const int longest = std::clamp(settings_.max_edge_ring + 1, 4, static_cast<int>(kMaxStarRing));
    return static_cast<std::size_t>(longest);
  }

  // ---- the worst tets, attacked (Stellar's order) --------------------------------------------
  // Once the face passes find nothing, each bad tet (is_bad) is attacked, worst first (ties by
  // its vertices' input places): of the swaps of its six edges (rings of up to max_edge_ring
  // tets; boundary edges when the boundary is mutable) and the multi-face
  // removals of its four faces (sandwich_walk.hpp), the one whose worst new tet is best is
  // made, if it beats the old tets' worst. Its new tets below the bound join the queue. Edges
  // and faces are taken in the order of the tet's vertices' input places and the first of
  // equal choices wins, so what is done depends on the mesh alone.
  bool attacks() const {
    return settings_.attack_worst && settings_.recursion && settings_.edge_swapping && !is_delaunay_criterion();
  }

  using TetKey = std::array<std::uint32_t, 4>;  // a tet's vertices' input places, ascending
  struct Attack {
    double quality;
    TetKey key;
    Face face;  // a face of the tet, to find it by
    bool operator>(const Attack& o) const { return quality != o.quality ? quality > o.quality : key > o.key; }
  };

  TetKey key_of(Cell c) const {
    TetKey k{};
    const auto v = view_.cell_vertices(c);
    for (std::size_t i = 0; i < 4; ++i) k[i] = view_.input_order(v[i]);
    std::sort(k.begin(), k.end());
    return k;
  }

  void attack_worst_tets() {
    touched_complete_ = false;  // the next pass must not hold faces by touched_, which misses the attack's
    std::vector<Attack> bad;
    for (Face f : view_.faces_in_scope()) {
      for (Cell c : view_.face_cells(f)) {
        if (view_.is_cell(c) && is_bad(c)) bad.push_back({quality_of(c), key_of(c), f});
      }
    }
    std::sort(bad.begin(), bad.end(), std::greater<>());  // a tet's entries side by side
    bad.erase(std::unique(bad.begin(), bad.end(), [](const Attack& a, const Attack& b) { return a.key == b.key; }),
              bad.end());
    std::priority_queue<Attack, std::vector<Attack>, std::greater<>> queue(std::greater<>(), std::move(bad));
    while (!queue.empty() && !deadline_due()) {
      const Attack a = queue.top();
      queue.pop();
      const auto c = tet_of(a);
      if (!c || attack_known_to_fail(*c)) continue;
      const auto best = best_attack(*c);
      made_.clear();
      attacking_ = true;
      const bool swapped = best && apply_candidate(*best);
      if (swapped) drain_pending();  // the faces of the new tets, tried as the recursion does
      attacking_ = false;
      pending_.clear();
      if (!swapped) {
        if (settings_.skip_unchanged) attack_failed_.set(*c, clock_.now());
        continue;
      }
      for (Cell made : made_) {  // the new tets still here; the bad ones join the queue
        if (is_bad(made)) queue.push({quality_of(made), key_of(made), view_.cell_faces(made)[0]});
      }
    }
  }

  // Whether the tet's attack failed before and all it reads is as it was then. It reads tets
  // around its edges and tets holding its vertices or its neighbours' fourth vertices (the
  // sandwiches' u and w), and any swap changing one touches that vertex (TouchClock). A
  // failure is the tet's own if the tet was born by then (its id may be another's since).
  bool attack_known_to_fail(Cell c) const {
    const Tick failed = attack_failed_.get(c);
    if (failed == 0 || born_.get(c) > failed) return false;
    for (Vertex x : view_.cell_vertices(c)) {
      if (clock_.touched_after(x, failed)) return false;
    }
    for (Face f : view_.cell_faces(c)) {
      const Cell other = walk_detail::across(view_, f, c);
      if (!view_.is_cell(other)) continue;
      for (Vertex x : view_.cell_vertices(other)) {
        if (clock_.touched_after(x, failed)) return false;
      }
    }
    return true;
  }

  bool is_bad(Cell c) { return min_sine_below(c, settings_.only_below_sine.value_or(settings_.attack_below_sine)); }

  // Whether a dihedral angle of the tet has a sine below `bound`.
  bool min_sine_below(Cell c, double bound) {
    if (settings_.choice.criterion == Criterion::max_min_sine) return quality_of(c) < bound;
    const auto v = view_.cell_vertices(c);
    const Point a = at(v[0]), b = at(v[1]), d = at(v[2]), e = at(v[3]);
    return quality::tet_min_sine(a.data(), b.data(), d.data(), e.data()) < bound;
  }

  // The entry's tet, if it still lives: a tet of its face with its vertices.
  std::optional<Cell> tet_of(const Attack& a) const {
    if (!view_.is_live(a.face)) return std::nullopt;
    for (Cell c : view_.face_cells(a.face)) {
      if (view_.is_cell(c) && key_of(c) == a.key) return c;
    }
    return std::nullopt;
  }

  std::optional<Candidate> best_attack(Cell c) {
    const auto cv = view_.cell_vertices(c);
    const auto faces = view_.cell_faces(c);
    std::array<Vertex, 4> v = cv;
    std::sort(v.begin(), v.end(), [&](Vertex x, Vertex y) { return view_.input_order(x) < view_.input_order(y); });
    std::optional<Candidate> best;
    const auto keep = [&](std::optional<Candidate> found) {
      if (found && (!best || found->worst > best->worst)) best = found;
    };
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = i + 1; j < 4; ++j) keep(edge_attack(v[i], v[j], c));
    }
    for (std::size_t k = 0; k < 4; ++k) keep(face_attack(faces[static_cast<std::size_t>(index_in(cv, v[k]))]));
    return best;
  }

  // The edge's best swap, if it improves. Its failure is remembered as try_ring_swap's is (the
  // same outcome: it depends on the star alone), so an edge whose ends are untouched since is
  // not walked again.
  std::optional<Candidate> edge_attack(Vertex s, Vertex n, Cell c) {
    const Tick failed = edge_failure(ring_failures_, s, n);
    if (failed > 0 && ends_untouched_since(s, n, failed)) return std::nullopt;
    auto found = edge_attack_now(s, n, c);
    if (!found && settings_.skip_unchanged) remember_failure(ring_failures_, s, n);
    return found;
  }

  std::optional<Candidate> edge_attack_now(Vertex s, Vertex n, Cell c) {
    const auto star = star_of(s, n, c);
    if (!star || static_cast<int>(star->cells.size()) > settings_.max_edge_ring) return std::nullopt;
    const std::size_t tets = star->cells.size();
    if (star->closed) {
      if (!uniform(*star)) return std::nullopt;
      return ring_candidate(*star, tets == 3 ? SwapKind::three_two : SwapKind::edge, {});
    }
    if (!boundary_edge_swaps() || tets < 2) return std::nullopt;
    const auto boundary = reconnectable_boundary(*star);
    if (!boundary) return std::nullopt;
    return ring_candidate(*star, tets == 2 ? SwapKind::two_two : SwapKind::boundary_edge, *boundary);
  }

  // The face's best multi-face removal, if it improves. All it reads are tets holding u or w
  // (sandwich_walk.hpp), so its failure stands while neither is touched and the face's tets
  // were born by then (a face made since has a newer one).
  std::optional<Candidate> face_attack(Face f) {
    const Tick failed = settings_.skip_unchanged ? removal_failed_.get(f) : 0;
    if (failed > 0 && face_removal_unchanged(f, failed)) return std::nullopt;
    auto found = face_attack_now(f);
    if (!found && settings_.skip_unchanged) removal_failed_.set(f, clock_.now());
    return found;
  }

  bool face_removal_unchanged(Face f, Tick failed) const {
    const auto cells = view_.face_cells(f);
    for (std::size_t side = 0; side < 2; ++side) {
      const Cell c = cells[side];
      if (!view_.is_cell(c)) return true;  // on the boundary: nothing to remove, then as now
      if (born_.get(c) > failed) return false;
      if (clock_.touched_after(walk_detail::vertex_opposite(view_, c, f), failed)) return false;
    }
    return true;
  }

  std::optional<Candidate> face_attack_now(Face f) {
    const auto sandwich = sandwich_of(view_, f, kMaxRemovedFaces);
    if (!sandwich) return std::nullopt;
    std::vector<Point> points;
    points.reserve(sandwich->vertices.size());
    for (Vertex x : sandwich->vertices) points.push_back(at(x));
    const Point u = at(sandwich->u), w = at(sandwich->w);
    const TetQuality quality = quality_function();
    // No choice can beat less than the worst tet of the tree; the one made must beat its own.
    double tree_worst = std::numeric_limits<double>::infinity();
    for (const auto& cells : sandwich->cells) tree_worst = std::min(tree_worst, worst_of(cells));
    const FaceRemovalProblem problem{u, w, points, sandwich->tree, quality, improvement_threshold(tree_worst)};
    const auto best = best_face_removal(problem);
    if (!best) return std::nullopt;
    Candidate out{{}, {}, best->faces.size() == 1 ? SwapKind::two_three : SwapKind::multi_face, Model{}, best->worst};
    for (int i : best->faces) {
      for (Cell old : sandwich->cells[static_cast<std::size_t>(i)]) out.old.push_back(old);
    }
    if (!improves(worst_of_cells(std::span<const Cell>(out.old)), best->worst)) return std::nullopt;
    for (const auto& e : best->edges) {
      out.next.push_back({sandwich->w, sandwich->u, sandwich->vertices[static_cast<std::size_t>(e[0])],
                          sandwich->vertices[static_cast<std::size_t>(e[1])]});
    }
    return out;
  }

  View& view_;
  Swap3DSettings settings_;
  // The attack's new tets still live: those of its swap and of the recursion after it (attacking_).
  std::vector<Cell> made_;
  bool attacking_ = false;
  std::uint32_t deadline_countdown_ = 0;  // deadline_due's count of tries
  std::vector<Face> pending_;
  EntityValues<Cell, double, CellIndexOf> quality_;  // quality_of's memory, live tets only (NaN: not known)
  Swap3DResult result_;
  SwapKindCounts kinds_;  // result_.by_kind, counted without naming each swap
  Clock clock_;
  EdgeMemo<std::uint32_t, Tick> beyond_edge_failures_;  // try_beyond_edge's failures
  EdgeMemo<std::uint32_t, Tick> ring_failures_;         // try_ring_swap's failures
  EntityValues<Face, Tick, FaceIndexOf> last_failure_;  // when each face last failed (failure_mark; 0: never)
  // The tick each live tet was made at (0: before the first). A gone tet's stays until its
  // id is reused, and record() sets it then: only live tets' are read.
  EntityValues<Cell, Tick, CellIndexOf> born_;
  EntityValues<Cell, Tick, CellIndexOf> attack_failed_;  // when each tet's attack last failed (0: never)
  EntityValues<Face, Tick, FaceIndexOf> removal_failed_;  // when each face's multi-face removal last failed
  bool decided_by_its_tets_ = false;  // try_face_now's failure was decided by its face's two tets
  // Holding back (start_pass): each starting face's place in the pass's start list, which
  // are held back, the pass's queue while it holds some, and the tick the pass started at.
  EntityValues<Face, std::uint32_t, FaceIndexOf> start_order_;
  EntityValues<Face, std::uint8_t, FaceIndexOf> held_;
  EntityValues<Face, std::uint8_t, FaceIndexOf> wants_;  // the Delaunay sweeps' faces wanting a swap
  // tracks_gone: the faces this sweep's swaps deleted (a map only for views naming faces by
  // their vertices, which are hashable).
  std::conditional_t<NamesFacesByVertices<View>, FlatMap<Face, std::uint8_t>, std::monostate> gone_;
  std::size_t wanting_ = 0;
  WorstFirstQueue<Face>* held_queue_ = nullptr;
  std::vector<Vertex> touched_;    // the vertices touched in this pass (or the last), each once
  bool touched_complete_ = false;  // whether touched_ holds every vertex touched since the last pass began
  Tick pass_start_ = 0;  // the clock when the worst-first pass began
  std::vector<std::pair<Tick, std::uint32_t>> push_ticks_;  // each swap of the pass: its tick, its first push
  std::optional<BlockGrid> grid_;  // the worst-first passes' blocks, made by the first of them
};

}  // namespace meshswap::swap
