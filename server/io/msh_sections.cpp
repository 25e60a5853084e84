// MshScanner: the counted sections, $Nodes and $Elements, in versions 2.x and 4.1.
#include <algorithm>

#include "io/msh_scanner.hpp"

namespace meshswap::io::detail {

// The node tags are recorded and every element node is checked against them: gmsh 4.8
// crashes (segmentation fault) on an element naming an undefined node in some cases (2.2:
// node N+1 when the nodes are 1..N; 4.1: node -1).

void MshScanner::nodes_v2() {
  enter("Nodes", "nodes", 0);
  declared_ = ascii_count();
  if (binary_) in_.skip_line();
  node_tags_.clear();
  for (; seen_ < declared_; ++seen_) {
    if (binary_) {
      node_tags_.push_back(bin_i32());
      bin_skip(3, sizeof(double));
    } else {
      node_tags_.push_back(int32_value());
      ascii_skip(3);
    }
  }
  node_tags_.seal();
  expect_end();
}

void MshScanner::check_node(std::int64_t element, std::int64_t node) const {
  if (node_tags_.place(node)) return;
  fail("element " + std::to_string(element) + " names node " + std::to_string(node) + ", which the file does not define");
}

// A 2.x element's third tag counts the partitions it belongs to, their ids follow. gmsh 4.8
// turns them into partition entities as it reads, and crashes on some inconsistent ones
// (found by fuzz_read_mesh), so a 2.x element in any partition is refused before gmsh reads.
void MshScanner::check_no_partitions_v2(std::int64_t element, std::uint64_t index, std::int64_t value) const {
  if (index != 2 || value == 0) return;
  fail("$Elements: element " + std::to_string(element) + " lies in " + std::to_string(value) +
       " partition(s): meshswap does not read partitioned 2.x files (save the mesh unpartitioned, or as 4.1)");
}

void MshScanner::elements_v2() {
  enter("Elements", "elements", 0);
  declared_ = ascii_count();
  if (!binary_) {
    for (; seen_ < declared_; ++seen_) {
      const auto tag = int32_value();
      const auto type = int32_value();
      const auto tags = ascii_count();
      for (std::uint64_t t = 0; t < tags; ++t) check_no_partitions_v2(tag, t, int32_value());
      for (auto k = nodes_of(type); k > 0; --k) check_node(tag, int32_value());
    }
  } else {
    in_.skip_line();
    while (seen_ < declared_) {
      const auto type = bin_i32();
      const auto n = static_cast<std::uint32_t>(bin_i32());
      const auto tags = static_cast<std::uint32_t>(bin_i32());
      const auto nodes = nodes_of(type);
      for (std::uint32_t e = 0; e < n && seen_ < declared_; ++e, ++seen_) {
        const auto tag = bin_i32();
        for (std::uint32_t t = 0; t < tags; ++t) check_no_partitions_v2(tag, t, bin_i32());
        for (auto k = nodes; k > 0; --k) check_node(tag, bin_i32());
      }
    }
  }
  expect_end();
}

std::int64_t MshScanner::int_value() { return binary_ ? bin_i32() : ascii_int(); }

std::int32_t MshScanner::int32_value() {
  const auto v = int_value();
  if (v < INT32_MIN || v > INT32_MAX) fail("value " + std::to_string(v) + " out of range in $" + section_ + " (line " + std::to_string(in_.line()) + ")");
  return static_cast<std::int32_t>(v);
}

int MshScanner::dim_value() {
  const auto d = int_value();
  if (d < 0 || d > 3) fail("entity dimension " + std::to_string(d) + " in $" + section_ + " (line " + std::to_string(in_.line()) + ")");
  return static_cast<int>(d);
}

std::uint64_t MshScanner::size_value() { return binary_ ? bin_u64() : ascii_count(); }

std::int64_t MshScanner::tag_value() { return binary_ ? static_cast<std::int64_t>(bin_u64()) : ascii_int(); }

std::uint64_t MshScanner::v4_header(std::uint64_t& total) {
  if (binary_) in_.skip_line();
  const auto blocks = size_value();
  total = size_value();
  size_value();  // min tag
  size_value();  // max tag
  return blocks;
}

// gmsh 4.8 crashes (segmentation fault) on a 4.1 node tag below 0 or above INT_MAX.
std::int64_t MshScanner::node_tag_v4() {
  const auto tag = tag_value();
  if (tag < 0 || tag > INT32_MAX)
    fail("node tag " + std::to_string(tag) + " in $Nodes is out of range (0 to 2147483647) (line " +
         std::to_string(in_.line()) + ")");
  return tag;
}

/// n nodes of per_node numbers each, x y z first: to the collector, or skipped.
void MshScanner::node_coordinates_v4(std::uint64_t n, std::uint64_t per_node) {
  Msh41Collector* const into = sink();
  if (!into) {
    if (binary_) bin_skip(n, per_node * sizeof(double));
    else ascii_skip(n * per_node);
    return;
  }
  for (std::uint64_t i = 0; i < n; ++i)
    for (std::uint64_t k = 0; k < per_node; ++k) {
      if (binary_) {
        const double x = bin_f64();
        if (k < 3) into->coordinate(x);
        continue;
      }
      const auto t = in_.token();
      if (t.empty()) ends_inside();
      if (t.front() == '$') section_short(t);
      if (k >= 3) continue;
      const auto x = parse_number(t);
      if (!x) {  // gmsh is to read the file, and give its own message for it
        into->give_up();
        return ascii_skip((n - i) * per_node - k - 1);
      }
      into->coordinate(*x);
    }
}

void MshScanner::nodes_v4() {
  enter("Nodes", "entity blocks", 0);
  std::uint64_t total = 0;
  declared_ = v4_header(total);
  node_tags_.clear();
  if (sink()) sink()->expect_nodes(std::min<std::uint64_t>(total, in_.remaining() / 8));  // >= 8 bytes a node
  std::uint64_t held = 0;
  for (; seen_ < declared_; ++seen_) {
    const auto dim = dim_value();
    const auto entity = int32_value();
    const auto parametric = int32_value();
    if (parametric != 0 && parametric != 1) fail("parametric flag " + std::to_string(parametric) + " in $Nodes");
    const auto n = size_value();
    const std::uint64_t per_node = 3 + (parametric == 1 && dim > 0 ? static_cast<std::uint64_t>(dim) : 0);
    Msh41Collector* const into = sink();  // the tags give it no cause to give up
    if (into) into->node_block(dim, entity);
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::int64_t tag = node_tag_v4();
      node_tags_.push_back(tag);
      if (into) into->node_tag(tag);
    }
    node_coordinates_v4(n, per_node);
    held += n;
  }
  node_tags_.seal();
  expect_end();
  enter("Nodes", "nodes", total);
  check_total(held);
}

void MshScanner::elements_v4() {
  enter("Elements", "entity blocks", 0);
  std::uint64_t total = 0;
  declared_ = v4_header(total);
  std::uint64_t held = 0;
  for (; seen_ < declared_; ++seen_) {
    const auto dim = dim_value();
    const auto entity = int32_value();
    const auto type = int32_value();
    const auto nodes = nodes_of(type);
    const auto n = size_value();
    // An element takes at least 2 bytes per number in ASCII, 8 in binary: a bound on n to
    // reserve for, whatever the file claims.
    Msh41Collector* const into = sink();  // the elements give it no cause to give up
    if (into) into->element_block(dim, entity, type, std::min<std::uint64_t>(n, in_.remaining() / (2 * (1 + nodes))), nodes);
    for (std::uint64_t e = 0; e < n; ++e) {
      const auto tag = tag_value();
      if (into) into->element_tag(tag);
      for (auto k = nodes; k > 0; --k) {
        const auto node = tag_value();
        check_node(tag, node);
        if (into) into->element_node(node);
      }
    }
    held += n;
  }
  expect_end();
  enter("Elements", "elements", total);
  check_total(held);
}

}  // namespace meshswap::io::detail
