#include "cli_args.hpp"

#include <charconv>
#include <sstream>

namespace meshswap::cli {

ParsedArgs::ParsedArgs(int argc, char** argv, int first, const std::vector<OptionSpec>& spec) {
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const OptionSpec* found = nullptr;
    for (const OptionSpec& s : spec) {
      if (s.name == name) found = &s;
    }
    if (!found) throw UsageError("unknown option --" + name);
    if (!found->takes_value) {
      if (inline_value) throw UsageError("option --" + name + " takes no value");
      values_[name] = "";
    } else if (inline_value) {
      values_[name] = *inline_value;
    } else {
      if (i + 1 >= argc) throw UsageError("option --" + name + " needs a value");
      values_[name] = argv[++i];
    }
  }
}

std::optional<std::string> ParsedArgs::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::uint64_t ParsedArgs::number(const std::string& name, std::uint64_t fallback, std::uint64_t min,
                                 std::uint64_t max) const {
  auto text = value(name);
  if (!text) return fallback;
  std::uint64_t n = 0;
  const char* end = text->data() + text->size();
  auto [ptr, ec] = std::from_chars(text->data(), end, n);
  if (ec != std::errc() || ptr != end || text->empty()) {
    throw UsageError("--" + name + " needs a non-negative integer, got '" + *text + "'");
  }
  if (n < min || n > max) {
    throw UsageError("--" + name + " must be between " + std::to_string(min) + " and " + std::to_string(max));
  }
  return n;
}

std::optional<double> ParsedArgs::real_between(const std::string& name, double low, double high) const {
  auto text = value(name);
  if (!text) return std::nullopt;
  double x = 0;
  const char* end = text->data() + text->size();
  auto [ptr, ec] = std::from_chars(text->data(), end, x);
  if (ec != std::errc() || ptr != end || text->empty()) {
    throw UsageError("--" + name + " needs a number, got '" + *text + "'");
  }
  if (!(x > low && x < high)) {
    std::ostringstream range;
    range << "--" << name << " must be above " << low << " and below " << high;
    throw UsageError(range.str());
  }
  return x;
}

void ParsedArgs::expect_positional(std::size_t n, const std::string& what) const {
  if (positional_.size() < n) throw UsageError("missing " + what);
  if (positional_.size() > n) throw UsageError("unexpected argument '" + positional_[n] + "'");
}

}  // namespace meshswap::cli
