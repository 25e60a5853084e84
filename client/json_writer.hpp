#pragma once
// Kept over capnp's JsonCodec: that writes 64-bit integers and non-finite numbers as strings;
// the report's readers want numbers, and null.
// JsonWriter: writes one JSON document, pretty-printed, in the order the calls make it.
// Numbers that are not finite become null (JSON has no NaN).
#include <cstdint>
#include <string>
#include <vector>

namespace meshswap::cli {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  /// The next value belongs to this key (inside an object).
  JsonWriter& key(const std::string& k);
  JsonWriter& value(const std::string& s);
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  JsonWriter& value(double x);
  JsonWriter& value(std::uint64_t n);
  JsonWriter& value(std::int64_t n);
  JsonWriter& value(int n) { return value(static_cast<std::int64_t>(n)); }
  JsonWriter& value(bool b);
  const std::string& str() const { return out_; }

 private:
  void before_value();
  void newline();
  static std::string quoted(const std::string& s);

  std::string out_;
  std::vector<bool> first_in_scope_;
  bool after_key_ = false;
};

}  // namespace meshswap::cli
