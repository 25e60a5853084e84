#pragma once
// MshScanner: walks the sections of a .msh file (2.x or 4.1, ASCII or binary) and checks that
// every section is closed and every counted section (nodes, elements) holds exactly what it
// declares (internal to io/; see file_structure.hpp).
//
//   $MeshFormat  version file-type data-size [binary: int 1]  $EndMeshFormat
//   $Nodes    2.x: count, then count x (tag x y z)
//             4.1: blocks nodes minTag maxTag, then per block: dim tag parametric n,
//                  n tags, n x (x y z [u v w])
//   $Elements 2.x ASCII: count, then count x (tag type ntags tags... nodes...)
//             2.x binary: count, then blocks (type n ntags) + n x (tag tags... nodes...)
//             4.1: blocks elements minTag maxTag, then per block: dim tag type n,
//                  n x (tag nodes...)
//   $PhysicalNames  count, then count x (dim tag "name")
//   $Entities (4.1)  points curves surfaces volumes, then per point: tag x y z nPhysical
//                    physical..., per other entity: tag box(6) nPhysical physical...
//                    nBounding bounding...
//   any other $Name ... $EndName is skipped.
// Element nodes must name defined nodes, and dimensions, tags and types be in range: gmsh 4.8
// crashes (segmentation fault) on some of those faults instead of reporting them.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/file_structure.hpp"
#include "io/msh41_collector.hpp"
#include "io/sorted_tags.hpp"
#include "io/text_scanner.hpp"

namespace meshswap::io::detail {

class MshScanner {
 public:
  /// `collector`, if given, is handed a 4.1 file's content as it is checked.
  MshScanner(std::string_view bytes, const std::filesystem::path& file, const NodesPerType& nodes_per_type,
             Msh41Collector* collector = nullptr)
      : in_(bytes), file_(file), nodes_per_type_(nodes_per_type), collector_(collector) {}

  void run();
  /// After run(): the counts $PartitionedEntities opens with, if the file has that section.
  const std::optional<MshPartitions>& partitions() const { return partitions_; }

 private:
  void format_section();
  void physical_names();
  void entities_v4();
  void entity_v4(int dim);
  void partitioned_entities_v4();
  void partitioned_entity_v4(int dim);
  void entity_rest_v4(int dim);
  void nodes_v2();
  void elements_v2();
  void check_no_partitions_v2(std::int64_t element, std::uint64_t index, std::int64_t value) const;
  void nodes_v4();
  void elements_v4();
  void skip_section(std::string_view name);
  void enter(std::string_view section, const char* noun, std::uint64_t declared);
  void expect_end();
  void check_total(std::uint64_t held) const;
  void check_node(std::int64_t element, std::int64_t node) const;

  std::int64_t ascii_int();
  std::uint64_t ascii_count();
  void ascii_skip(std::uint64_t tokens);
  std::int64_t int_value();    ///< an int: binary 4 bytes, or an ASCII token
  std::int32_t int32_value();  ///< int_value() that must fit an int (gmsh reads %d)
  int dim_value();             ///< an entity dimension, 0..3
  std::uint64_t size_value();  ///< a count: binary 8 bytes (size_t), or an ASCII token
  std::int64_t tag_value();    ///< a 4.1 node/element tag: binary 8 bytes, or an ASCII token
  std::int64_t node_tag_v4();  ///< tag_value() of a 4.1 node, in the range gmsh 4.8 survives
  std::uint64_t v4_header(std::uint64_t& total);
  void node_coordinates_v4(std::uint64_t n, std::uint64_t per_node);
  Msh41Collector* sink() const { return collector_ && collector_->collecting() ? collector_ : nullptr; }
  std::int32_t bin_i32();
  std::uint64_t bin_u64();
  double bin_f64();
  void bin_skip(std::uint64_t count, std::uint64_t size);
  std::uint64_t nodes_of(std::int64_t type) const;

  [[noreturn]] void fail(const std::string& reason) const;
  [[noreturn]] void ends_inside() const;
  [[noreturn]] void section_short(std::string_view found) const;

  TextScanner in_;
  const std::filesystem::path& file_;
  const NodesPerType& nodes_per_type_;
  int major_ = 0;
  bool binary_ = false;
  bool swap_ = false;
  std::string section_;
  const char* noun_ = "";
  std::uint64_t declared_ = 0;
  std::uint64_t seen_ = 0;
  SortedTags<std::int64_t> node_tags_;  ///< the $Nodes tags, sealed after $Nodes
  Msh41Collector* collector_;
  std::optional<MshPartitions> partitions_;
};

}  // namespace meshswap::io::detail
