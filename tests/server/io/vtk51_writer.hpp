#pragma once
// A test-side writer of the legacy VTK version 5.1 layout, as VTK 9 writes it (CELLS m size,
// then OFFSETS and CONNECTIVITY arrays), ASCII or BINARY (big-endian). meshswap's own writer
// writes only the older layout (n x "k i1 .. ik"), and the 5.1 files the reader is tested
// on must come from somewhere other than the reader. It writes what it is given without any
// check, so a test can give it faults. Header-only and free of gtest: tests/fuzz/fuzz_seeds.cpp
// writes its 5.1 seeds with it too.
#include <bit>
#include <charconv>
#include <cstdint>
#include <string>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::io::test {

/// One CELL_DATA array of one component.
struct VtkCellArray {
  std::string name;
  std::vector<double> values;  ///< its tuples (a FIELD array declares values.size())
  std::string type = "int";    ///< int, vtktypeint32, vtktypeint64, float or double
  bool as_field = true;        ///< in FIELD FieldData (VTK 9, meshio); false: SCALARS + LOOKUP_TABLE
};

/// What a 5.1 file is written from: cell c's points are connectivity[offsets[c] .. offsets[c+1]).
struct Vtk51Content {
  std::vector<double> xyz;
  std::vector<std::int64_t> offsets{0};
  std::vector<std::int64_t> connectivity;
  std::vector<int> types;
  /// Under one CELL_DATA header; the SCALARS arrays first, then one FIELD of the others.
  std::vector<VtkCellArray> cell_data;
  std::int64_t cell_data_count = -1;  ///< CELL_DATA's count; -1: types.size()
};

struct Vtk51Layout {
  bool binary = false;
  std::string index_type = "vtktypeint64";  ///< of OFFSETS and CONNECTIVITY
  /// "METADATA / INFORMATION 0 / empty line" after POINTS and after each CELL_DATA array,
  /// where VTK 9 puts it.
  bool metadata = false;
};

/// The cells and points of `m` (VTK type 10 or 5), without CELL_DATA.
inline Vtk51Content vtk51_of(const MeshData& m) {
  Vtk51Content v;
  v.xyz.assign(m.xyz.begin(), m.xyz.end());
  const auto per = static_cast<std::size_t>(m.dim + 1);
  for (std::size_t c = 0; c < m.cell_count(); ++c) {
    for (std::size_t k = 0; k < per; ++k) v.connectivity.push_back(m.cells[c * per + k]);
    v.offsets.push_back(static_cast<std::int64_t>(v.connectivity.size()));
    v.types.push_back(m.dim == 3 ? 10 : 5);
  }
  return v;
}

/// The region tag of each cell of `m`, as an array called `name`.
inline VtkCellArray region_array(const std::string& name, const MeshData& m) {
  VtkCellArray a{name, {}};
  for (const auto& r : m.cell_class) a.values.push_back(r.tag);
  return a;
}

namespace vtk51 {

inline void put_big_endian(std::string& out, std::uint64_t bits, int bytes) {
  for (int k = bytes - 1; k >= 0; --k) out += static_cast<char>((bits >> (8 * k)) & 0xff);
}

/// Bytes of a value of `type` in a binary file.
inline int type_bytes(const std::string& type) {
  return type == "vtktypeint64" || type == "double" || type == "long" ? 8 : 4;
}

/// ASCII: a value ends with a space, or with a newline when it ends a row.
inline void put_integer(std::string& out, std::int64_t v, const std::string& type, bool binary, bool row_end = true) {
  if (binary) return put_big_endian(out, static_cast<std::uint64_t>(v), type_bytes(type));
  char text[24];
  out.append(text, std::to_chars(text, text + sizeof text, v).ptr);
  out += row_end ? '\n' : ' ';
}

/// ASCII: the shortest text that reads back to `v`.
inline void put_real(std::string& out, double v, const std::string& type, bool binary, bool row_end = true) {
  if (!binary) {
    char text[32];
    out.append(text, std::to_chars(text, text + sizeof text, v).ptr);
    out += row_end ? '\n' : ' ';
  } else if (type == "double") {
    put_big_endian(out, std::bit_cast<std::uint64_t>(v), 8);
  } else if (type == "float") {
    put_big_endian(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)), 4);
  } else {
    put_integer(out, static_cast<std::int64_t>(v), type, true);
  }
}

/// The end of an array's data: a binary array's bytes are followed by a newline.
inline void end_array(std::string& out, const Vtk51Layout& layout, bool may_have_metadata) {
  if (layout.binary) out += '\n';
  if (layout.metadata && may_have_metadata) out += "METADATA\nINFORMATION 0\n\n";
}

inline void put_cell_data(std::string& out, const Vtk51Content& v, const Vtk51Layout& layout) {
  const auto n = v.cell_data_count >= 0 ? v.cell_data_count : static_cast<std::int64_t>(v.types.size());
  out += "CELL_DATA " + std::to_string(n) + "\n";
  std::vector<const VtkCellArray*> fields;
  for (const auto& a : v.cell_data) {
    if (a.as_field) {
      fields.push_back(&a);
      continue;
    }
    out += "SCALARS " + a.name + " " + a.type + " 1\nLOOKUP_TABLE default\n";
    for (const double x : a.values) put_real(out, x, a.type, layout.binary);
    end_array(out, layout, true);
  }
  if (fields.empty()) return;
  out += "FIELD FieldData " + std::to_string(fields.size()) + "\n";
  for (const auto* a : fields) {
    out += a->name + " 1 " + std::to_string(a->values.size()) + " " + a->type + "\n";
    for (const double x : a->values) put_real(out, x, a->type, layout.binary);
    end_array(out, layout, true);
  }
}

}  // namespace vtk51

/// `v` as a "# vtk DataFile Version 5.1" UNSTRUCTURED_GRID file: POINTS double, CELLS
/// (offsets.size(), connectivity.size()), OFFSETS, CONNECTIVITY, CELL_TYPES, and CELL_DATA
/// when `v` has arrays.
inline std::string vtk51_text(const Vtk51Content& v, const Vtk51Layout& layout = {}) {
  using namespace vtk51;
  std::string out = "# vtk DataFile Version 5.1\nmeshswap test\n";
  out += layout.binary ? "BINARY\n" : "ASCII\n";
  out += "DATASET UNSTRUCTURED_GRID\nPOINTS " + std::to_string(v.xyz.size() / 3) + " double\n";
  for (std::size_t i = 0; i < v.xyz.size(); ++i) put_real(out, v.xyz[i], "double", layout.binary, i % 3 == 2);
  end_array(out, layout, true);
  out += "CELLS " + std::to_string(v.offsets.size()) + " " + std::to_string(v.connectivity.size()) + "\n";
  out += "OFFSETS " + layout.index_type + "\n";
  for (const auto o : v.offsets) put_integer(out, o, layout.index_type, layout.binary);
  end_array(out, layout, false);
  out += "CONNECTIVITY " + layout.index_type + "\n";
  for (std::size_t i = 0, end = 1; i < v.connectivity.size(); ++i) {  // a row per cell, offsets[end] ending it
    const auto at = static_cast<std::int64_t>(i);
    while (end + 1 < v.offsets.size() && at >= v.offsets[end]) ++end;
    const bool row_end = i + 1 == v.connectivity.size() || (end < v.offsets.size() && at + 1 == v.offsets[end]);
    put_integer(out, v.connectivity[i], layout.index_type, layout.binary, row_end);
  }
  end_array(out, layout, false);
  out += "CELL_TYPES " + std::to_string(v.types.size()) + "\n";
  for (const int t : v.types) put_integer(out, t, "int", layout.binary);
  end_array(out, layout, false);
  if (!v.cell_data.empty()) put_cell_data(out, v, layout);
  return out;
}

}  // namespace meshswap::io::test
