#include "io/text_scanner.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <string>

namespace meshswap::io::detail {
void TextScanner::skip_space() {
  while (pos_ < data_.size()) {
    if (is_space(data_[pos_])) {
      ++pos_;
    } else if (comments_ && data_[pos_] == '#') {
      const auto eol = data_.find('\n', pos_);
      pos_ = eol == std::string_view::npos ? data_.size() : eol + 1;
    } else {
      break;
    }
  }
}

bool TextScanner::at_end() {
  skip_space();
  return pos_ >= data_.size();
}

std::string_view TextScanner::token() {
  skip_space();
  const std::size_t start = pos_;
  while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
  return data_.substr(start, pos_ - start);
}

std::string_view TextScanner::peek() {
  const std::size_t saved = pos_;
  const auto t = token();
  pos_ = saved;
  return t;
}

std::optional<std::string_view> TextScanner::quoted() {
  while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t')) ++pos_;
  if (pos_ >= data_.size() || data_[pos_] != '"') return std::nullopt;
  const auto close = data_.find_first_of("\"\n", pos_ + 1);
  if (close == std::string_view::npos || data_[close] != '"') return std::nullopt;
  const auto text = data_.substr(pos_ + 1, close - pos_ - 1);
  pos_ = close + 1;
  return text;
}

void TextScanner::skip_line() {
  const auto eol = data_.find('\n', pos_);
  pos_ = eol == std::string_view::npos ? data_.size() : eol + 1;
}

std::string_view TextScanner::rest_of_line() {
  const std::size_t start = pos_;
  skip_line();
  auto line = data_.substr(start, pos_ - start);
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  return line;
}

bool TextScanner::skip_bytes(std::size_t n) {
  if (data_.size() - pos_ < n) return false;
  pos_ += n;
  return true;
}

bool TextScanner::read_raw(void* out, std::size_t n) {
  if (data_.size() - pos_ < n) return false;
  std::memcpy(out, data_.data() + pos_, n);
  pos_ += n;
  return true;
}

bool TextScanner::skip_past(std::string_view text) {
  const auto at = data_.find(text, pos_);
  if (at == std::string_view::npos) return false;
  pos_ = at + text.size();
  return true;
}

std::size_t TextScanner::line() const {
  return 1 + static_cast<std::size_t>(std::count(data_.begin(), data_.begin() + static_cast<std::ptrdiff_t>(pos_), '\n'));
}

std::optional<std::int64_t> parse_integer(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size() || token.empty()) return std::nullopt;
  return value;
}

std::optional<double> parse_number(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || end != token.data() + token.size()) return std::nullopt;
  if (ec == std::errc()) return value;
  if (ec != std::errc::result_out_of_range) return std::nullopt;
  // from_chars leaves the value as it was when it is out of range: strtod gives what C gives
  // (+-inf above the largest double, 0 or a subnormal below the smallest).
  return std::strtod(std::string(token).c_str(), nullptr);
}

bool is_number(std::string_view token) { return parse_number(token).has_value(); }

}  // namespace meshswap::io::detail
