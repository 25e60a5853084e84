#pragma once
// TetSoup: a tetrahedral mesh as the parallel swap (patch_rounds.hpp) hands it from round to
// round, in flat arrays that any database can fill and take back.
//
//   vertex v (0, 1, 2 ... = its place in the input): coordinates; never changed
//   cell c:  4 vertices (positively oriented); its region; face_models[i], the model entity of
//            face i (opposite vertex i): the region itself inside it, else a model face;
//            id, its name for the whole swap: the first soup's cells are 0, 1, 2 ... in its
//            order, and the cells the swaps make are numbered on, as patch_rounds.hpp's log
//            makes them
//
// A model entity is a non-negative number; model_dims[m] is its dimension (2: a model face,
// 3: a region). No two cells share a face's three vertices on the same side.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "support/huge_pages.hpp"

namespace meshswap::swap {

struct TetSoup {
  std::span<const std::array<double, 3>> coords;  // by vertex; outlives the soup
  std::vector<int> model_dims;                    // by model entity
  LargeVector<std::array<std::uint32_t, 4>> cells;
  LargeVector<std::int32_t> regions;
  LargeVector<std::array<std::int32_t, 4>> face_models;
  LargeVector<std::uint64_t> ids;

  std::size_t cell_count() const { return cells.size(); }
  void reserve(std::size_t n) {
    cells.reserve(n);
    regions.reserve(n);
    face_models.reserve(n);
    ids.reserve(n);
  }
  void push_back(const std::array<std::uint32_t, 4>& vertices, std::int32_t region,
                 const std::array<std::int32_t, 4>& faces, std::uint64_t id) {
    cells.push_back(vertices);
    regions.push_back(region);
    face_models.push_back(faces);
    ids.push_back(id);
  }
  void clear_cells() {
    cells.clear();
    regions.clear();
    face_models.clear();
    ids.clear();
  }
};

}  // namespace meshswap::swap
