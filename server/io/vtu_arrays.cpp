// vtu_reals, vtu_integers: a .vtu DataArray's values in each format (vtu_arrays.hpp).
#include "io/vtu_arrays.hpp"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "io/binary_numbers.hpp"
#include "io/text_format.hpp"
#include "io/text_scanner.hpp"
#include "io/vtu_bytes.hpp"

namespace meshswap::io::detail {
namespace {

/// A DataArray type: its size in bytes and kind.
struct VtuScalar {
  std::string_view name;
  int bytes;
  bool real;
  bool is_signed;
};

constexpr VtuScalar kVtuScalars[] = {
    {"Int8", 1, false, true},     {"Int16", 2, false, true},    {"Int32", 4, false, true},   {"Int64", 8, false, true},
    {"UInt8", 1, false, false},   {"UInt16", 2, false, false},  {"UInt32", 4, false, false}, {"UInt64", 8, false, false},
    {"Float32", 4, true, true},   {"Float64", 8, true, true}};

const VtuScalar& scalar_of(const VtuDataArray& array, const VtuArrayPlace& place) {
  for (const VtuScalar& s : kVtuScalars)
    if (s.name == array.type) return s;
  place.fail("unsupported type '" + excerpt(array.type) + "' (meshswap reads Int8 to Int64, UInt8 to UInt64, Float32, Float64)");
}

/// One value's bits in the file's byte order -> a double (any type) or an integer (integer types).
double real_at(const unsigned char* p, const VtuScalar& s, bool big_endian) {
  return number_of_bits(unsigned_bits(p, s.bytes, big_endian), s.bytes, s.real, s.is_signed);
}

std::int64_t integer_at(const unsigned char* p, const VtuScalar& s, bool big_endian, std::uint64_t i, const VtuArrayPlace& place) {
  const std::uint64_t v = unsigned_bits(p, s.bytes, big_endian);
  if (s.is_signed) return sign_extended(v, s.bytes);
  if (v > static_cast<std::uint64_t>(INT64_MAX))
    place.fail("value " + std::to_string(i) + " is " + std::to_string(v) + ", beyond what meshswap reads (2^63 - 1)");
  return static_cast<std::int64_t>(v);
}

/// Parses an attribute that must be a non-negative integer if present; `fallback` if absent.
std::int64_t count_attribute(const std::string& text, const char* name, std::int64_t fallback, const VtuArrayPlace& place) {
  if (text.empty()) return fallback;
  const auto v = parse_integer(text);
  if (!v || *v < 0) place.fail(std::string(name) + " is '" + excerpt(text) + "', not a count");
  return *v;
}

/// What the array must hold: the caller's count, else NumberOfTuples x NumberOfComponents if
/// it says, else nothing.
std::optional<VtuExpected> expected_of(const VtuDataArray& array, const std::optional<VtuExpected>& expected,
                                       const VtuArrayPlace& place) {
  if (expected) return expected;
  const std::int64_t components = count_attribute(array.components, "NumberOfComponents", 1, place);
  if (components < 1 || components > 64) place.fail("NumberOfComponents is " + std::to_string(components) + " (1 to 64)");
  const std::int64_t tuples = count_attribute(array.tuples, "NumberOfTuples", -1, place);
  if (tuples < 0) return std::nullopt;
  if (tuples > INT64_MAX / components) place.fail("NumberOfTuples is " + array.tuples + ", more than any file holds");
  return VtuExpected{tuples * components, "its NumberOfTuples"};
}

void check_count(std::uint64_t held, const std::optional<VtuExpected>& expected, const VtuArrayPlace& place) {
  if (expected && held != static_cast<std::uint64_t>(expected->values))
    place.fail("it holds " + std::to_string(held) + " values, but " + expected->because + " calls for " +
               std::to_string(expected->values));
}

/// format="ascii": whitespace-separated numbers, as many as expected.
template <class T>
std::vector<T> ascii_values(const VtuDataArray& array, const std::optional<VtuExpected>& expected, const VtuArrayPlace& place) {
  std::vector<T> out;
  TextScanner in(array.text);
  for (std::string_view token = in.token(); !token.empty(); token = in.token()) {
    if (expected && static_cast<std::int64_t>(out.size()) == expected->values)
      place.fail("it holds more than the " + std::to_string(expected->values) + " values " + expected->because + " calls for");
    if constexpr (std::is_same_v<T, double>) {
      const auto v = parse_number(token);
      if (!v) place.fail("value " + std::to_string(out.size()) + " is '" + excerpt(token) + "', not a number");
      out.push_back(*v);
    } else {
      const auto v = parse_integer(token);
      if (!v) place.fail("value " + std::to_string(out.size()) + " is '" + excerpt(token) + "', not an integer");
      out.push_back(*v);
    }
  }
  if (expected && static_cast<std::int64_t>(out.size()) < expected->values)
    place.fail("truncated: it holds only " + std::to_string(out.size()) + " of the " + std::to_string(expected->values) +
               " values " + expected->because + " calls for");
  return out;
}

/// The source of a binary or appended array's bytes.
VtuByteSource source_of(const VtuDataArray& array, const VtuEncoding& encoding, const VtuArrayPlace& place) {
  if (array.format == "binary") return VtuByteSource(array.text, true, place);
  if (!encoding.has_appended) place.fail("it is appended, but the file has no <AppendedData>");
  const std::int64_t offset = count_attribute(array.offset, "its offset", -1, place);
  if (offset < 0) place.fail("it is appended but has no offset");
  if (static_cast<std::uint64_t>(offset) > encoding.appended.size())
    place.fail("its offset " + std::to_string(offset) + " is past the end of the appended data (" +
               std::to_string(encoding.appended.size()) + (encoding.appended_base64 ? " characters of base64)" : " bytes)"));
  return VtuByteSource(encoding.appended.substr(static_cast<std::size_t>(offset)), encoding.appended_base64, place);
}

/// format="binary" or "appended": the header, then the data's values.
template <class T>
std::vector<T> binary_values(const VtuDataArray& array, const VtuScalar& scalar, const VtuEncoding& encoding,
                             const std::optional<VtuExpected>& expected, const VtuArrayPlace& place) {
  VtuByteSource source = source_of(array, encoding, place);
  const auto width = static_cast<std::uint64_t>(scalar.bytes);
  const auto check_size = [&](std::uint64_t bytes) {
    if (bytes % width != 0)
      place.fail("it holds " + std::to_string(bytes) + " bytes, not a whole number of " + std::string(scalar.name) + " values");
    check_count(bytes / width, expected, place);
  };
  std::string storage;
  const std::string_view data = vtu_data_bytes(source, encoding, storage, check_size, place);
  std::vector<T> out;
  out.reserve(data.size() / width);
  const auto* p = reinterpret_cast<const unsigned char*>(data.data());
  for (std::uint64_t i = 0; i < data.size() / width; ++i, p += width) {
    if constexpr (std::is_same_v<T, double>) out.push_back(real_at(p, scalar, encoding.big_endian));
    else out.push_back(integer_at(p, scalar, encoding.big_endian, i, place));
  }
  return out;
}

template <class T>
std::vector<T> values_of(const VtuDataArray& array, const VtuEncoding& encoding, const std::optional<VtuExpected>& wanted,
                         const std::filesystem::path& file) {
  const VtuArrayPlace place{file, array.label()};
  const VtuScalar& scalar = scalar_of(array, place);
  if (!std::is_same_v<T, double> && scalar.real)
    place.fail("its type is " + std::string(scalar.name) + ", where an integer type (Int8 to UInt64) is needed");
  const std::optional<VtuExpected> expected = expected_of(array, wanted, place);
  if (array.format == "ascii") return ascii_values<T>(array, expected, place);
  if (array.format == "binary" || array.format == "appended") return binary_values<T>(array, scalar, encoding, expected, place);
  place.fail("unsupported format '" + excerpt(array.format) + "' (ascii, binary or appended)");
}

}  // namespace

std::vector<double> vtu_reals(const VtuDataArray& array, const VtuEncoding& encoding,
                              const std::optional<VtuExpected>& expected, const std::filesystem::path& file) {
  return values_of<double>(array, encoding, expected, file);
}

std::vector<std::int64_t> vtu_integers(const VtuDataArray& array, const VtuEncoding& encoding,
                                       const std::optional<VtuExpected>& expected, const std::filesystem::path& file) {
  return values_of<std::int64_t>(array, encoding, expected, file);
}

}  // namespace meshswap::io::detail
