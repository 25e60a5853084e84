#include "quality/flat_mesh.hpp"

#include <stdexcept>
#include <string>

namespace meshswap::quality {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("meshswap::quality: " + what);
}

void check_cell(std::size_t cell, const std::uint32_t* v, std::size_t n, std::size_t nverts) {
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i] >= nverts) {
      fail("cell " + std::to_string(cell) + " refers to vertex " + std::to_string(v[i]) +
           " but there are only " + std::to_string(nverts) + " vertices");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (v[i] == v[j]) {
        fail("cell " + std::to_string(cell) + " has vertex " + std::to_string(v[i]) + " twice");
      }
    }
  }
}

}  // namespace

void check_flat_mesh(int dim, std::span<const double> xyz,
                     const std::vector<std::uint32_t>& cells) {
  check_coordinates(xyz);
  check_cells(dim, cells, vertex_count(xyz));
}

void check_coordinates(std::span<const double> xyz) {
  if (xyz.size() % 3 != 0) {
    fail("coordinate array holds " + std::to_string(xyz.size()) + " values, not a multiple of 3");
  }
}

void check_cells(int dim, const std::vector<std::uint32_t>& cells, std::size_t nverts) {
  if (dim != 2 && dim != 3) fail("dimension must be 2 or 3, not " + std::to_string(dim));
  const std::size_t per_cell = static_cast<std::size_t>(dim + 1);
  if (cells.size() % per_cell != 0) {
    fail("cell array holds " + std::to_string(cells.size()) + " indices, not a multiple of " +
         std::to_string(per_cell));
  }
  for (std::size_t c = 0; c < cells.size() / per_cell; ++c) {
    check_cell(c, &cells[c * per_cell], per_cell, nverts);
  }
}

}  // namespace meshswap::quality
