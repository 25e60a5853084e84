// MshScanner: the model sections, $PhysicalNames and (4.1) $Entities and $PartitionedEntities.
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
  entity_rest_v4(dim);
}

/// After an entity's tag (and a piece's parent and parts): its box or point, physical tags
/// and (not a point) bounding entities.
void MshScanner::entity_rest_v4(int dim) {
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

/// parts, ghosts (tag part each), counts of points curves surfaces volumes, then per piece:
/// tag parentDim parentTag nParts part... and the rest as in $Entities (msh_parts.hpp).
void MshScanner::partitioned_entities_v4() {
  enter("PartitionedEntities", "partitioned entities", 0);
  if (binary_) in_.skip_line();
  const std::uint64_t parts = size_value();
  const std::uint64_t ghosts = size_value();
  partitions_ = MshPartitions{parts, ghosts};
  if (ghosts > 0 && sink()) sink()->give_up();  // gmsh is to read ghost cells (and read_msh_part refuses them)
  for (std::uint64_t g = 0; g < ghosts; ++g) (void)int32_value(), (void)int32_value();
  std::uint64_t counts[4];
  for (auto& c : counts) c = size_value();
  for (int dim = 0; dim < 4; ++dim) {
    declared_ = counts[dim];
    for (seen_ = 0; seen_ < declared_; ++seen_) partitioned_entity_v4(dim);
  }
  expect_end();
}

void MshScanner::partitioned_entity_v4(int dim) {
  const int tag = int32_value();
  const int parent_dim = int32_value();
  const int parent_tag = int32_value();
  if (sink()) sink()->partitioned_entity(dim, tag, parent_dim, parent_tag);
  for (auto n = size_value(); n > 0; --n) (void)int32_value();  // the parts it lies in
  entity_rest_v4(dim);
}

}  // namespace meshswap::io::detail
