#pragma once
// A cursor over a file's bytes for the structure checks of file_structure.hpp (internal to
// io/): whitespace-separated tokens, optional '#' comments, raw binary values.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace meshswap::io::detail {

class TextScanner {
 public:
  explicit TextScanner(std::string_view data, bool hash_comments = false)
      : data_(data), comments_(hash_comments) {}

  /// True when only whitespace (and comments) remain.
  bool at_end();
  /// The next token, or empty at the end.
  std::string_view token();
  /// The next token if it is 1 to 18 decimal digits (the common case of a count or a tag,
  /// read without making a token); nullopt, and nothing consumed, otherwise.
  std::optional<std::int64_t> plain_integer() {
    skip_space();
    std::size_t at = pos_;
    std::int64_t value = 0;
    while (at < data_.size() && at - pos_ < 18 && data_[at] >= '0' && data_[at] <= '9')
      value = value * 10 + (data_[at++] - '0');
    if (at == pos_ || (at < data_.size() && !is_space(data_[at]))) return std::nullopt;
    pos_ = at;
    return value;
  }
  std::string_view peek();
  /// A "double-quoted" string on the current line (the quotes dropped); nullopt if none.
  std::optional<std::string_view> quoted();
  /// Moves past the rest of the current line (used before binary data).
  void skip_line();
  /// The rest of the current line, without its line end; moves past it.
  std::string_view rest_of_line();
  /// Reads n raw bytes; false (position unchanged) if fewer remain.
  bool skip_bytes(std::size_t n);
  bool read_raw(void* out, std::size_t n);
  /// Moves just past the first occurrence of `text`; false if there is none.
  bool skip_past(std::string_view text);
  /// Bytes after the current position.
  std::size_t remaining() const { return data_.size() - pos_; }
  /// 1-based line number of the current position.
  std::size_t line() const;

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skip_space();
  std::string_view data_;
  std::size_t pos_ = 0;
  bool comments_;
};

/// Whole-token parses; nullopt if the token is not such a number.
std::optional<std::int64_t> parse_integer(std::string_view token);
/// A decimal number as strtod reads it (out of range: +-inf or 0), "inf" and "nan" included.
std::optional<double> parse_number(std::string_view token);
bool is_number(std::string_view token);

}  // namespace meshswap::io::detail
