#include "io/vtk_cell_types.hpp"

namespace meshswap::io::detail {

int vtk_points_of_type(std::int64_t type) {
  switch (type) {
    case 1: return 1;
    case 3: return 2;
    case 5: return 3;
    case 8: case 9: case 10: return 4;
    case 11: case 12: return 8;
    case 13: return 6;
    case 14: return 5;
    case 21: return 3;
    case 22: return 6;
    case 23: return 8;
    case 24: return 10;
    case 25: return 20;
    default: return 0;
  }
}

bool is_variable_size_vtk_type(std::int64_t type) { return type == 2 || type == 4 || type == 6 || type == 7; }

std::string vtk_cell_problem(std::int64_t cell, std::int64_t type, std::int64_t points) {
  const int needed = vtk_points_of_type(type);
  if (needed == 0 && !is_variable_size_vtk_type(type))
    return "unsupported VTK cell type " + std::to_string(type) + " (cell " + std::to_string(cell) + ")";
  if (needed != 0 && needed != points)
    return "cell " + std::to_string(cell) + " has " + std::to_string(points) + " points but its VTK type " +
           std::to_string(type) + " needs " + std::to_string(needed);
  if (points < 1 || points > kMaxVtkCellPoints)
    return "cell " + std::to_string(cell) + " has " + std::to_string(points) + " points (1 to " +
           std::to_string(kMaxVtkCellPoints) + " are read)";
  return {};
}

}  // namespace meshswap::io::detail
