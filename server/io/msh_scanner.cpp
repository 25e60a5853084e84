// MshScanner: the section loop, $MeshFormat, data access and messages.
#include "io/msh_scanner.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include "io/mesh_file_error.hpp"
#include "io/text_format.hpp"

namespace meshswap::io::detail {
namespace {

template <class T>
T byte_swapped(T v) {
  std::array<unsigned char, sizeof(T)> b;
  std::memcpy(b.data(), &v, sizeof(T));
  std::reverse(b.begin(), b.end());
  std::memcpy(&v, b.data(), sizeof(T));
  return v;
}

}  // namespace

void check_msh_structure(std::string_view bytes, const std::filesystem::path& file, const NodesPerType& nodes_per_type) {
  MshScanner(bytes, file, nodes_per_type).run();
}

std::optional<GmshModel> read_msh_structure(std::string_view bytes, const std::filesystem::path& file,
                                            const NodesPerType& nodes_per_type,
                                            std::optional<MshPartitions>* partitions) {
  Msh41Collector collector;
  MshScanner scanner(bytes, file, nodes_per_type, &collector);
  scanner.run();
  if (partitions) *partitions = scanner.partitions();
  return collector.finish();
}

void MshScanner::run() {
  if (in_.token() != "$MeshFormat")
    fail("not a .msh file of version 2 or 4.1: it does not start with $MeshFormat");
  format_section();
  while (!in_.at_end()) {
    const auto t = in_.token();
    if (t.front() != '$') fail("unexpected text '" + excerpt(t) + "' between sections (line " + std::to_string(in_.line()) + ")");
    const auto name = t.substr(1);
    if (name == "PhysicalNames") physical_names();
    else if (name == "Entities" && major_ == 4) entities_v4();
    else if (name == "PartitionedEntities" && major_ == 4) partitioned_entities_v4();
    else if (name == "Nodes") major_ == 2 ? nodes_v2() : nodes_v4();
    else if (name == "Elements") major_ == 2 ? elements_v2() : elements_v4();
    else skip_section(name);
  }
}

void MshScanner::format_section() {
  enter("MeshFormat", "", 0);
  const std::string version(in_.token());
  if (version == "2" || version.starts_with("2.")) major_ = 2;
  else if (version == "4.1") major_ = 4;
  else fail("unsupported .msh version '" + excerpt(version) + "' (supported: 2.2 and 4.1)");
  if (major_ != 4 && sink()) sink()->give_up();
  const auto file_type = ascii_int();
  if (file_type != 0 && file_type != 1) fail("unknown .msh file type " + std::to_string(file_type));
  if (ascii_int() != 8) fail("unsupported .msh data size (only 8 is supported)");
  binary_ = file_type == 1;
  if (binary_) {
    in_.skip_line();
    const std::int32_t one = bin_i32();
    if (one != 1 && byte_swapped(one) != 1) fail("binary .msh file without a valid byte-order mark");
    swap_ = one != 1;
  }
  expect_end();
}

void MshScanner::skip_section(std::string_view name) {
  if (sink()) sink()->give_up();
  const std::string end = "$End" + std::string(name);
  if (!in_.skip_past(end)) fail("truncated: section $" + std::string(name) + " is not closed by " + end);
}

void MshScanner::enter(std::string_view section, const char* noun, std::uint64_t declared) {
  section_ = section;
  noun_ = noun;
  declared_ = declared;
  seen_ = 0;
}

void MshScanner::expect_end() {
  const std::string end = "$End" + section_;
  const auto t = in_.token();
  if (t == end) return;
  if (t.empty() || (end.starts_with(t) && in_.at_end())) fail("truncated: the file ends before " + end);
  fail("$" + section_ + " section holds more than it declares (" + std::to_string(declared_) + " " + noun_ +
       "): found '" + excerpt(t) + "' where " + end + " should be (line " +
       std::to_string(in_.line()) + ")");
}

void MshScanner::check_total(std::uint64_t held) const {
  if (held == declared_) return;
  fail("$" + section_ + " declares " + std::to_string(declared_) + " " + noun_ + " but its entity blocks hold " +
       std::to_string(held));
}

std::int64_t MshScanner::ascii_int() {
  if (const auto v = in_.plain_integer()) return *v;
  const auto t = in_.token();
  if (t.empty()) ends_inside();
  if (t.front() == '$') section_short(t);
  const auto v = parse_integer(t);
  if (!v) fail("expected an integer in $" + section_ + ", found '" + excerpt(t) + "' (line " + std::to_string(in_.line()) + ")");
  return *v;
}

std::uint64_t MshScanner::ascii_count() {
  const auto v = ascii_int();
  if (v < 0) fail("negative count " + std::to_string(v) + " in $" + section_ + " (line " + std::to_string(in_.line()) + ")");
  return static_cast<std::uint64_t>(v);
}

void MshScanner::ascii_skip(std::uint64_t tokens) {
  for (std::uint64_t i = 0; i < tokens; ++i) {
    const auto t = in_.token();
    if (t.empty()) ends_inside();
    if (t.front() == '$') section_short(t);
  }
}

std::int32_t MshScanner::bin_i32() {
  std::int32_t v = 0;
  if (!in_.read_raw(&v, sizeof v)) ends_inside();
  return swap_ ? byte_swapped(v) : v;
}

std::uint64_t MshScanner::bin_u64() {
  std::uint64_t v = 0;
  if (!in_.read_raw(&v, sizeof v)) ends_inside();
  return swap_ ? byte_swapped(v) : v;
}

double MshScanner::bin_f64() {
  double v = 0;
  if (!in_.read_raw(&v, sizeof v)) ends_inside();
  return swap_ ? byte_swapped(v) : v;
}

void MshScanner::bin_skip(std::uint64_t count, std::uint64_t size) {
  if (size != 0 && count > UINT64_MAX / size) ends_inside();
  if (!in_.skip_bytes(count * size)) ends_inside();
}

std::uint64_t MshScanner::nodes_of(std::int64_t type) const {
  const int n = type > 0 && type < 1000 ? nodes_per_type_(static_cast<int>(type)) : 0;
  if (n <= 0) fail("unknown element type " + std::to_string(type) + " in $Elements");
  return static_cast<std::uint64_t>(n);
}

void MshScanner::fail(const std::string& reason) const { throw MeshFileError(file_, reason); }

void MshScanner::ends_inside() const {
  std::string progress;
  if (*noun_) progress = " (after " + std::to_string(seen_) + " of " + std::to_string(declared_) + " " + noun_ + ")";
  fail("truncated: the file ends inside its $" + section_ + " section" + progress);
}

void MshScanner::section_short(std::string_view found) const {
  fail("truncated $" + section_ + " section: it declares " + std::to_string(declared_) + " " + noun_ +
       " but holds only " + std::to_string(seen_) + " (found " + excerpt(found) + " at line " +
       std::to_string(in_.line()) + ")");
}

}  // namespace meshswap::io::detail
