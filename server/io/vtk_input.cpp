#include "io/vtk_input.hpp"

#include <optional>

#include "io/binary_numbers.hpp"
#include "io/mesh_file_error.hpp"
#include "io/text_format.hpp"

namespace meshswap::io::detail {
namespace {

constexpr VtkType kTypes[] = {
    {"bit", 0, false, false},           {"unsigned_char", 1, false, false}, {"char", 1, false, true},
    {"unsigned_short", 2, false, false}, {"short", 2, false, true},         {"unsigned_int", 4, false, false},
    {"int", 4, false, true},             {"unsigned_long", 8, false, false}, {"long", 8, false, true},
    {"float", 4, true, true},            {"double", 8, true, true},          {"vtkIdType", 8, false, true},
    {"vtktypeint8", 1, false, true},     {"vtktypeuint8", 1, false, false},  {"vtktypeint16", 2, false, true},
    {"vtktypeuint16", 2, false, false},  {"vtktypeint32", 4, false, true},   {"vtktypeuint32", 4, false, false},
    {"vtktypeint64", 8, false, true},    {"vtktypeuint64", 8, false, false}, {"vtktypefloat32", 4, true, true},
    {"vtktypefloat64", 8, true, true},
};

/// The bits of a binary legacy file's value at p (legacy VTK is big-endian).
std::uint64_t bits_at(const unsigned char* p, const VtkType& type) { return unsigned_bits(p, type.bytes, true); }

}  // namespace

const VtkType* vtk_type(std::string_view name) {
  for (const auto& t : kTypes)
    if (t.name == name) return &t;
  return nullptr;
}

std::int64_t VtkInput::count(std::string_view keyword) {
  const auto t = in_.token();
  const auto v = parse_integer(t);
  if (!v || *v < 0) fail(std::string(keyword) + ": expected a count, found '" + excerpt(t) + "'");
  if (*v > INT32_MAX && binary_)
    fail(std::string(keyword) + " declares " + std::to_string(*v) + ", more than meshswap reads (2147483647)");
  return *v;
}

const VtkType& VtkInput::type(std::string_view what) {
  const auto t = in_.token();
  const VtkType* type = vtk_type(t);
  if (!type) fail(std::string(what) + " of unknown type '" + excerpt(t) + "' (line " + std::to_string(in_.line()) + ")");
  return *type;
}

void VtkInput::begin_array(const VtkSection& section, const VtkType& type, std::int64_t items, int per_item) {
  if (!binary_) return;
  in_.skip_line();
  if (type.bytes == 0) fail(section.name + ": binary arrays of type '" + std::string(type.name) + "' are not read");
  // A binary count is below 2^31 (count()), per_item at most 64, a value at most 8 bytes.
  const auto bytes = static_cast<std::uint64_t>(items) * static_cast<std::uint64_t>(per_item) *
                     static_cast<std::uint64_t>(type.bytes);
  if (bytes <= in_.remaining()) return;
  fail("truncated " + section.name + " section: it declares " + std::to_string(items) + " " + section.noun +
       " (" + std::to_string(bytes) + " bytes) but the file ends before");
}

double VtkInput::real(const VtkSection& section, const VtkType& type, std::int64_t i, int per_item) {
  if (binary_) {
    const unsigned char* p = binary_value(section, type, i / per_item);
    return number_of_bits(bits_at(p, type), type.bytes, type.real, type.is_signed);
  }
  const auto t = ascii_value(section, i / per_item);
  const auto v = parse_number(t);
  if (!v) short_section(section, i / per_item, t);
  return *v;
}

std::int64_t VtkInput::integer(const VtkSection& section, const VtkType& type, std::int64_t i, int per_item) {
  if (binary_) {
    if (type.real) {
      const double v = real(section, type, i, per_item);
      if (v >= -9.2e18 && v <= 9.2e18 && v == static_cast<double>(static_cast<std::int64_t>(v)))
        return static_cast<std::int64_t>(v);
      fail(section.name + ": value " + std::to_string(i) + " is " + format_double(v) + ", not an integer");
    }
    const std::uint64_t v = bits_at(binary_value(section, type, i / per_item), type);
    return type.is_signed ? sign_extended(v, type.bytes) : static_cast<std::int64_t>(v & INT64_MAX);
  }
  const auto t = ascii_value(section, i / per_item);
  const auto v = parse_integer(t);
  if (!v) short_section(section, i / per_item, t);
  return *v;
}

void VtkInput::end_array(const VtkSection& section) {
  if (binary_) return;
  const auto next = in_.peek();
  if (next.empty() || !is_number(next)) return;
  fail(section.name + " section holds more than the " + std::to_string(section.declared) + " " + section.noun +
       " it declares (line " + std::to_string(in_.line()) + ")");
}

void VtkInput::fail(const std::string& reason) const { throw MeshFileError(file_, reason); }

std::string_view VtkInput::ascii_value(const VtkSection& section, std::int64_t item) {
  const auto t = in_.token();
  if (t.empty()) ends_inside(section, item);
  return t;
}

const unsigned char* VtkInput::binary_value(const VtkSection& section, const VtkType& type, std::int64_t item) {
  if (!in_.read_raw(raw_, static_cast<std::size_t>(type.bytes))) ends_inside(section, item);
  return raw_;
}

void VtkInput::ends_inside(const VtkSection& section, std::int64_t item) const {
  fail("truncated: the file ends inside " + section.name + " (after " + std::to_string(item) + " of " +
       std::to_string(section.declared) + " " + section.noun + ")");
}

void VtkInput::short_section(const VtkSection& section, std::int64_t item, std::string_view found) {
  fail("truncated " + section.name + " section: it declares " + std::to_string(section.declared) + " " + section.noun +
       " but holds only " + std::to_string(item) + " (found '" + excerpt(found) + "' at line " +
       std::to_string(in_.line()) + ")");
}

}  // namespace meshswap::io::detail
