#pragma once
// CellRecord: one cell of a TetSoup as it travels between ranks (migration, the final gather):
// its vertices (global: the input's vertex numbers), region, face models and name.
#include <array>
#include <cstdint>

#include "parallel/tet_soup.hpp"

namespace meshswap::mpi {

struct CellRecord {
  std::uint64_t id;
  std::array<std::uint32_t, 4> vertices;
  std::array<std::int32_t, 4> face_models;
  std::int32_t region;
  std::int32_t unused = 0;  // keeps the size a multiple of 8, every byte set
};
static_assert(sizeof(CellRecord) == 48);

inline CellRecord record_of(const swap::TetSoup& soup, std::size_t c) {
  return {soup.ids[c], soup.cells[c], soup.face_models[c], soup.regions[c]};
}

inline void push_record(swap::TetSoup& soup, const CellRecord& r) {
  soup.push_back(r.vertices, r.region, r.face_models, r.id);
}

}  // namespace meshswap::mpi
