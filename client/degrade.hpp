#pragma once
// Making a good 2D mesh poor the paper's way: swapping it with a worsening user-defined
// quality measure, so that the swap tool has something to repair.
#include "criteria/criterion.hpp"
#include "db/mesh_db.hpp"

namespace meshswap::cli {

/// Quality = the triangle's minimum angle sine, to be minimized: each swap makes the better
/// of its two triangles worse, until no swap can.
class WorseningMeasure : public swap::QualMeasure {
 public:
  double calc_quality(std::span<const std::array<double, 3>> cell) const override;
  bool should_minimize() const override { return true; }
};

/// Swaps a 2D mesh with WorseningMeasure (recursion on); returns the number of swaps.
std::size_t degrade_2d(db::MeshDb& mesh);

}  // namespace meshswap::cli
