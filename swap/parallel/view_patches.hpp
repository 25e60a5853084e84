#pragma once
// The parallel swap (patch_rounds.hpp) over any SwapView3D: the view's whole mesh read into a
// TetSoup, swapped there by rounds of patches, each round's swaps made on the view in turn
// (SwapLog), as the serial kernel would make its own. The view is read and changed by the
// calling thread alone; the patches' threads touch nothing but the soup.
//
// The soup is in the order of the cells' vertex tuples (their vertices' input places, sorted),
// its vertices by input place, so every view of one mesh gives the same soup: the same swaps,
// made on every view in the same order.
#include <algorithm>
#include <cstdint>
#include <map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "parallel/patch_rounds.hpp"
#include "support/vertex_tuple_order.hpp"

namespace meshswap::swap {

template <SwapView3D View>
class ViewSoup {
 public:
  using Cell = typename View::Cell;
  using Vertex = typename View::Vertex;
  using Model = typename View::Model;

  /// Each cell on the faces once (the view's faces in scope: the whole mesh).
  static LargeVector<Cell> cells_of(const View& view, const LargeVector<typename View::Face>& faces);

  /// The soup of these cells (cells_of the whole mesh).
  ViewSoup(View& view, LargeVector<Cell> listed) : view_(view) {
    const LargeVector<Cell> cells = sorted_by_vertex_tuple<4>(std::move(listed), [&](Cell c) {
      const auto v = view_.cell_vertices(c);
      return rising<4>({view_.input_order(v[0]), view_.input_order(v[1]), view_.input_order(v[2]),
                        view_.input_order(v[3])});
    });
    name_vertices(cells);
    soup_.coords = coords_;
    soup_.reserve(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) add_cell(cells[k]);
  }

  /// The cells named 0, 1, 2 ... in its order.
  TetSoup& soup() { return soup_; }

  /// Makes a round's swaps on the view, in order.
  void make(const SwapLog& log) {
    std::vector<Cell> old;
    std::vector<std::array<Vertex, 4>> made;
    for (const SwapLog::Swap& s : log.swaps) {
      old.clear();
      made.clear();
      for (std::uint32_t k = 0; k < s.old_count; ++k) old.push_back(cell_of_[log.old_ids[s.old_begin + k]]);
      for (std::uint32_t k = 0; k < s.new_count; ++k) {
        const auto& v = log.new_cells[s.new_begin + k];
        made.push_back({vertex_of_[v[0]], vertex_of_[v[1]], vertex_of_[v[2]], vertex_of_[v[3]]});
      }
      const Model boundary = s.new_boundary >= 0 && static_cast<std::size_t>(s.new_boundary) < models_.size()
                                 ? models_[static_cast<std::size_t>(s.new_boundary)]
                                 : Model{};
      for (Cell c : view_.replace_cells(old, made, boundary)) cell_of_.push_back(c);
    }
  }

 private:
  void name_vertices(const LargeVector<Cell>& cells) {
    std::uint32_t most = 0;
    for (Cell c : cells) {
      for (Vertex v : view_.cell_vertices(c)) most = std::max<std::uint32_t>(most, view_.input_order(v));
    }
    coords_.assign(cells.empty() ? 0 : std::size_t{most} + 1, {0, 0, 0});
    vertex_of_.assign(coords_.size(), Vertex{});
    for (Cell c : cells) {
      for (Vertex v : view_.cell_vertices(c)) {
        const std::uint32_t at = view_.input_order(v);
        vertex_of_[at] = v;
        coords_[at] = view_.coords(v);
      }
    }
  }

  std::int32_t model_number(const Model& m) {
    if constexpr (requires { m < m; }) {
      auto [it, added] = numbers_.try_emplace(m, static_cast<std::int32_t>(models_.size()));
      if (added) add_model(m);
      return it->second;
    } else {
      const auto at = std::find(models_.begin(), models_.end(), m);
      if (at != models_.end()) return static_cast<std::int32_t>(at - models_.begin());
      add_model(m);
      return static_cast<std::int32_t>(models_.size() - 1);
    }
  }
  void add_model(const Model& m) {
    models_.push_back(m);
    soup_.model_dims.push_back(view_.model_dim(m));
  }

  void add_cell(Cell c) {
    const auto v = view_.cell_vertices(c);
    const auto f = view_.cell_faces(c);
    std::array<std::int32_t, 4> faces{};
    for (std::size_t i = 0; i < 4; ++i) faces[i] = model_number(view_.face_model(f[i]));
    soup_.push_back({view_.input_order(v[0]), view_.input_order(v[1]), view_.input_order(v[2]), view_.input_order(v[3])},
                    model_number(view_.cell_region(c)), faces, soup_.cell_count());
    cell_of_.push_back(c);
  }

  View& view_;
  std::vector<std::array<double, 3>> coords_;
  std::vector<Vertex> vertex_of_;     // by soup vertex
  std::vector<Model> models_;         // by soup model
  std::map<Model, std::int32_t> numbers_;  // where models are ordered
  LargeVector<Cell> cell_of_;         // by cell name (the dead ones' names too)
  TetSoup soup_;
};

// Each cell once: by a flag per dense number where the view numbers cells, else a hash set.
template <SwapView3D View>
LargeVector<typename View::Cell> ViewSoup<View>::cells_of(const View& view,
                                                         const LargeVector<typename View::Face>& faces) {
  LargeVector<Cell> out;
  out.reserve(faces.size() / 2 + 16);
  auto each_cell = [&](auto first_time) {
    for (auto f : faces) {
      for (Cell c : view.face_cells(f)) {
        if (view.is_cell(c) && first_time(c)) out.push_back(c);
      }
    }
  };
  if constexpr (DenselyNumbersCells<View>) {
    std::vector<std::uint8_t> seen;
    each_cell([&](Cell c) {
      const std::size_t i = view.cell_index(c);
      if (i >= seen.size()) seen.resize(std::max(i + 1, 2 * seen.size()), 0);
      return std::exchange(seen[i], std::uint8_t{1}) == 0;
    });
  } else {
    std::unordered_set<Cell> seen;
    seen.reserve(faces.size() / 2 + 16);
    each_cell([&](Cell c) { return seen.insert(c).second; });
  }
  return out;
}

}  // namespace meshswap::swap
