#pragma once
// VtkInput: the values of a legacy VTK file, ASCII or BINARY, read through one cursor
// (internal to io/). A binary array is the raw big-endian values, starting on the line after
// its header; an ASCII array is whitespace-separated numbers. Every read says, when it fails,
// which section it was in, how many items the section declares and how many it holds, so a
// truncated or miscounted file is an error naming the place ("truncated POINTS section: it
// declares 5 points but holds only 4 ..."). Nothing is allocated for a count before the data
// for it is seen: a count of 10^12 costs nothing.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/text_scanner.hpp"

namespace meshswap::io::detail {

/// A VTK data type name ("double", "int", "vtktypeint64", ...): its binary size and kind.
struct VtkType {
  std::string_view name;
  int bytes = 0;  ///< 0: not a type this reader can read in binary (e.g. "bit")
  bool real = false;
  bool is_signed = true;
};

/// The type called `name`, or nullptr if VTK has no such type.
const VtkType* vtk_type(std::string_view name);

/// Where values are read for and what a message calls them: "POINTS", "points".
struct VtkSection {
  std::string name;
  std::string noun;
  std::int64_t declared = 0;  ///< items the section declares (a point is 3 values)
};

class VtkInput {
 public:
  VtkInput(std::string_view bytes, const std::filesystem::path& file) : in_(bytes), file_(file) {}

  void set_binary(bool binary) { binary_ = binary; }
  bool binary() const { return binary_; }

  std::string_view token() { return in_.token(); }
  std::string_view peek() { return in_.peek(); }
  bool at_end() { return in_.at_end(); }
  void skip_line() { in_.skip_line(); }
  std::string_view rest_of_line() { return in_.rest_of_line(); }
  std::size_t line() const { return in_.line(); }

  /// A non-negative count after a keyword; in binary files at most INT32_MAX (what the
  /// 32-bit indices of the mesh can number).
  std::int64_t count(std::string_view keyword);
  /// The next token, which must name a VTK type; `what` names it in messages.
  const VtkType& type(std::string_view what);

  /// Moves to the data of an array: past the header line in a binary file; checks there that
  /// `items` x `per_item` values of `type` remain (so a huge count fails before anything is read).
  void begin_array(const VtkSection& section, const VtkType& type, std::int64_t items, int per_item);
  /// Moves to the data of an array whose length is known only as it is read (a legacy cell
  /// list): past the header line in a binary file. Each read then checks for the file's end.
  void begin_values() {
    if (binary_) in_.skip_line();
  }
  /// Value `i` (0-based, of `per_item` per item) of an array; integers must be integral.
  double real(const VtkSection& section, const VtkType& type, std::int64_t i, int per_item);
  std::int64_t integer(const VtkSection& section, const VtkType& type, std::int64_t i, int per_item);
  /// An ASCII array must end where it declares: no further number follows.
  void end_array(const VtkSection& section);

  [[noreturn]] void fail(const std::string& reason) const;

 private:
  std::string_view ascii_value(const VtkSection& section, std::int64_t item);
  const unsigned char* binary_value(const VtkSection& section, const VtkType& type, std::int64_t item);
  [[noreturn]] void short_section(const VtkSection& section, std::int64_t item, std::string_view found);
  [[noreturn]] void ends_inside(const VtkSection& section, std::int64_t item) const;

  TextScanner in_;
  const std::filesystem::path& file_;
  bool binary_ = false;
  unsigned char raw_[8] = {};
};

}  // namespace meshswap::io::detail
