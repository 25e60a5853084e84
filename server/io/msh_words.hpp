#pragma once
// MshWords: the numbers of a .msh 4.1 file, as text (file type 0) or as gmsh's binary (file
// type 1), written by the same calls (internal to io/).
//   text:   numbers on a line separated by one space, each record ended by line();
//           integers in decimal, reals the shortest text that reads back to the same double
//   binary: each number's bytes in this machine's order (the $MeshFormat's int 1 tells a
//           reader which), no separators; a section's data is followed by a line break
//           before its $End line, as gmsh writes it
// The format's types: i32 its "int" (dimensions, entity tags, element types), u64 its
// "size_t" (counts, node and element tags), f64 its "double".
#include <cstdint>
#include <string>
#include <string_view>

#include "io/output_file.hpp"

namespace meshswap::io::detail {

class MshWords {
 public:
  MshWords(OutputFile& out, bool binary) : out_(out), binary_(binary) {}

  MshWords& i32(std::int64_t v) {
    if (binary_) out_.put_bytes(static_cast<std::int32_t>(v));
    else space().put(v);
    return *this;
  }
  MshWords& u64(std::uint64_t v) {
    if (binary_) out_.put_bytes(v);
    else space().put(static_cast<std::int64_t>(v));
    return *this;
  }
  MshWords& f64(double v) {
    if (binary_) out_.put_bytes(v);
    else space().put_double(v);
    return *this;
  }
  /// The end of a record: a line break in text, nothing in binary.
  MshWords& line() {
    if (!binary_) out_.put("\n");
    at_line_start_ = true;
    return *this;
  }
  /// "$name" on a line of its own, in both encodings.
  void begin(std::string_view name) { out_.put("$").put(name).put("\n"); }
  /// "$Endname" on a line of its own; in binary after a line break ending the data.
  void end(std::string_view name) {
    out_.put(binary_ ? "\n$End" : "$End").put(name).put("\n");
    at_line_start_ = true;
  }

 private:
  OutputFile& space() {
    if (!at_line_start_) out_.put(" ");
    at_line_start_ = false;
    return out_;
  }

  OutputFile& out_;
  bool binary_;
  bool at_line_start_ = true;
};

}  // namespace meshswap::io::detail
