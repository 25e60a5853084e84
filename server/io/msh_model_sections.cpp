// MshScanner: the model sections, $PhysicalNames and (4.1) $Entities.
#include "io/msh_scanner.hpp"

namespace meshswap::io::detail {

void MshScanner::physical_names() {
  enter("PhysicalNames", "names", 0);
  declared_ = ascii_count();
  for (; seen_ < declared_; ++seen_) {
    const bool binary = binary_;
    binary_ = false;  // the names are text in binary files too
    dim_value();
    int32_value();
    binary_ = binary;
    if (!in_.quoted()) fail("physical name " + std::to_string(seen_ + 1) + " is not a \"quoted\" name (line " + std::to_string(in_.line()) + ")");
  }
  expect_end();
}

void MshScanner::entities_v4() {
  enter("Entities", "entities", 0);
  if (binary_) in_.skip_line();
  std::uint64_t counts[4];
  for (auto& c : counts) c = size_value();
  for (int dim = 0; dim < 4; ++dim) {
    declared_ = counts[dim];
    for (seen_ = 0; seen_ < declared_; ++seen_) entity_v4(dim);
  }
  expect_end();
}

/// point: tag x y z nPhysical physical...; other: tag box(6) nPhysical physical... nBounding bounding...
void MshScanner::entity_v4(int dim) {
  int32_value();
  const std::uint64_t coordinates = dim == 0 ? 3 : 6;
  if (binary_) bin_skip(coordinates, sizeof(double));
  else ascii_skip(coordinates);
  for (auto n = size_value(); n > 0; --n) int32_value();
  if (dim == 0) return;
  for (auto n = size_value(); n > 0; --n)
    if (int32_value() == 0) fail("bounding entity tag 0 in $Entities (line " + std::to_string(in_.line()) + ")");
}

}  // namespace meshswap::io::detail
