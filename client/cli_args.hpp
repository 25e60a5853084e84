#pragma once
// Kept over kj::MainBuilder: that ends the process itself on a mistake, where meshswap throws
// UsageError for its own exit code 2.
// A small command-line parser: a subcommand's positional arguments and --options, checked
// against what the subcommand declares. Any mistake is a UsageError (exit code 2).
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace meshswap::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;   // without the leading "--"
  bool takes_value;
};

class ParsedArgs {
 public:
  /// Parses argv[first..argc). Options may come anywhere; "--name=value" and "--name value"
  /// are both accepted. Throws UsageError for unknown options or missing values.
  ParsedArgs(int argc, char** argv, int first, const std::vector<OptionSpec>& spec);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const;
  /// The option's value as an unsigned integer in [min, max], or fallback when absent.
  std::uint64_t number(const std::string& name, std::uint64_t fallback, std::uint64_t min, std::uint64_t max) const;
  /// The option's value as a real number strictly between low and high, if given.
  std::optional<double> real_between(const std::string& name, double low, double high) const;
  /// Throws UsageError unless there are exactly n positional arguments.
  void expect_positional(std::size_t n, const std::string& what) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
};

}  // namespace meshswap::cli
