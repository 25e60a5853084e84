// MshScanner: the model sections, $PhysicalNames and (4.1) $Entities.
#include "io/msh_scanner.hpp"

namespace meshswap::io::detail {

void MshScanner::physical_names() {
  enter("PhysicalNames", "names", 0);
  declared_ = ascii_count();
  for (; seen_ < declared_; ++seen_) {
    const bool binary = binary_;
    binary_ = false;  // the names are text in binary files too
    const int dim = dim_value();
    const int tag = int32_value();
    binary_ = binary;
    const auto name = in_.quoted();
    if (!name) fail("physical name " + std::to_string(seen_ + 1) + " is not a \"quoted\" name (line " + std::to_string(in_.line()) + ")");
    if (sink()) sink()->physical_name(dim, tag, *name);
  }
  expect_end();
}

void MshScanner::entities_v4() {
  enter("Entities", "entities", 0);
  if (binary_) in_.skip_line();
  if (sink()) sink()->entities_seen();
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
  const int tag = int32_value();
  if (sink()) sink()->entity(dim, tag);
  const std::uint64_t coordinates = dim == 0 ? 3 : 6;
  if (binary_) bin_skip(coordinates, sizeof(double));
  else ascii_skip(coordinates);
  for (auto n = size_value(); n > 0; --n) {
    const int physical = int32_value();
    if (sink()) sink()->entity_physical(physical);
  }
  if (dim == 0) return;
  for (auto n = size_value(); n > 0; --n) {
    const int bounding = int32_value();
    if (bounding == 0) fail("bounding entity tag 0 in $Entities (line " + std::to_string(in_.line()) + ")");
    if (sink()) sink()->entity_bounding(bounding);
  }
}

}  // namespace meshswap::io::detail
