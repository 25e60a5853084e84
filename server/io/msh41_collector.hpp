#pragma once
// Msh41Collector: what the structure check reads of a .msh 4.1 file, kept as the GmshModel
// gmsh would give (internal to io/), so a well-formed file is parsed once, by us, and gmsh
// never reads it. The check (MshScanner) hands over each value as it passes it.
//
// gmsh stays the reference for everything unusual: finish() gives nothing (and read_mesh
// then lets gmsh read the file, with gmsh's own messages) when the file holds a section
// other than $MeshFormat, $PhysicalNames, $Entities, $PartitionedEntities (without ghost
// entities), $Nodes and $Elements (periodic links, post-processing data, ...); names as a
// piece's parent an entity $Entities does not list; has no $Entities; lists an entity twice; names
// in a node or element block, or as a bounding entity, an entity $Entities does not list;
// gives an entity a physical tag twice or a tag below 1; holds an element of a type other than
// point, line, triangle or tetrahedron, or on an entity of another dimension than the
// element's; or a coordinate that is not a number.
//
// What it gives (as gmsh 4.8 reads such a file, checked by test_msh41_collector):
//   entities:  every entity of $Entities, no name, boundary = |bounding tags| in file order;
//   physicals: group (dim, p) holds each entity of dimension dim listing p, named by
//              $PhysicalNames where it names (dim, p); a name without an entity makes no group;
//   nodes:     tags, x y z (parametric coordinates dropped), the block's entity;
//   blocks:    one per element block of the file, in file order.
#include <climits>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/gmsh_model.hpp"

namespace meshswap::io::detail {

class Msh41Collector {
 public:
  /// Nothing more is collected, and finish() gives nothing: gmsh is to read the file.
  void give_up() {
    usable_ = false;
    model_ = GmshModel{};
  }
  bool collecting() const { return usable_; }

  void physical_name(int dim, int tag, std::string_view name) { names_[{dim, tag}] = std::string(name); }

  void entities_seen() { entities_seen_ = true; }
  void entity(int dim, int tag) { listed_.push_back({ModelRef{dim, tag}, {}, {}}); }
  /// A piece of a partitioned mesh's model entity (msh_parts.hpp): listed as an entity, and
  /// its parent kept (finish() gives nothing if the parent is not listed).
  void partitioned_entity(int dim, int tag, int parent_dim, int parent_tag) {
    entity(dim, tag);
    model_.parents[ModelRef{dim, tag}] = ModelRef{parent_dim, parent_tag};
  }
  void entity_physical(int tag) { listed_.back().physicals.push_back(tag); }
  void entity_bounding(int tag) {
    if (tag == INT_MIN) return give_up();  // no magnitude as an int: gmsh is to say what it makes of it
    listed_.back().bounding.push_back(tag < 0 ? -tag : tag);
  }

  /// Room for `nodes` more nodes (a bound the caller has checked against the bytes left).
  void expect_nodes(std::size_t nodes) {
    model_.node_tags.reserve(model_.node_tags.size() + nodes);
    model_.node_entity.reserve(model_.node_entity.size() + nodes);
    model_.coords.reserve(model_.coords.size() + 3 * nodes);
  }
  void node_block(int dim, int tag) { block_entity_ = ModelRef{dim, tag}; }
  void node_tag(std::int64_t tag) {
    model_.node_tags.push_back(static_cast<std::size_t>(tag));
    model_.node_entity.push_back(block_entity_);
  }
  void coordinate(double x) { model_.coords.push_back(x); }

  /// A block of elements of `type`, room made for `expected` of `nodes` nodes each (a bound
  /// the caller has checked against the bytes left).
  void element_block(int dim, int tag, int type, std::size_t expected, std::size_t nodes) {
    model_.blocks.push_back({type, ModelRef{dim, tag}, {}, {}});
    model_.blocks.back().tags.reserve(expected);
    model_.blocks.back().nodes.reserve(expected * nodes);
  }
  void element_tag(std::int64_t tag) { model_.blocks.back().tags.push_back(static_cast<std::size_t>(tag)); }
  void element_node(std::int64_t tag) { model_.blocks.back().nodes.push_back(static_cast<std::size_t>(tag)); }

  /// The model, or nullopt if gmsh is to read the file (see the top of this file).
  std::optional<GmshModel> finish();

 private:
  struct Listed {
    ModelRef ref;
    std::vector<int> physicals;
    std::vector<int> bounding;
  };
  std::optional<std::set<ModelRef>> listed_once() const;
  bool entities_usable(const std::set<ModelRef>& listed) const;
  bool blocks_usable(const std::set<ModelRef>& listed) const;
  void build_model();

  bool usable_ = true;
  bool entities_seen_ = false;
  std::vector<Listed> listed_;
  std::map<std::pair<int, int>, std::string> names_;
  ModelRef block_entity_;
  GmshModel model_;
};

}  // namespace meshswap::io::detail
