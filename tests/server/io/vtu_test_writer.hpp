#pragma once
// A test-side writer of .vtu files (VTK XML UnstructuredGrid) in every encoding the reader
// takes: ascii, binary (base64, UInt32 or UInt64 headers, uncompressed or zlib), appended raw
// or base64, little- or big-endian. meshswap's own writer writes ascii only, and the files the
// reader is tested on must come from somewhere other than the reader. It writes what it is
// given without any check, so a test can give it faults. Header-only and free of gtest:
// tests/fuzz/fuzz_seeds.cpp writes its .vtu seeds with it too. zlib compresses (the test's
// link names it).
#include <zlib.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace meshswap::io::test {

/// One DataArray: values of `type` (Int8 .. UInt64, Float32, Float64), `components` per tuple.
struct VtuTestArray {
  std::string name;
  std::string type = "Int32";
  int components = 1;
  std::vector<double> values;
};

/// What a .vtu file is written from (VTU's offsets: the end of each cell, no leading 0).
struct VtuTestContent {
  VtuTestArray points{"Points", "Float64", 3, {}};
  VtuTestArray connectivity{"connectivity", "Int64", 1, {}};
  VtuTestArray offsets{"offsets", "Int64", 1, {}};
  VtuTestArray types{"types", "UInt8", 1, {}};
  std::vector<VtuTestArray> cell_data;
  std::int64_t number_of_points = -1;  ///< -1: points.values.size() / 3
  std::int64_t number_of_cells = -1;   ///< -1: types.values.size()
};

struct VtuTestLayout {
  std::string format = "ascii";  ///< ascii, binary or appended
  bool uint64_header = false;
  bool zlib = false;
  bool big_endian = false;
  bool appended_base64 = false;
  bool header_apart = true;       ///< base64: the header encoded apart from the data (as VTK and meshio do)
  std::size_t block_size = 32768; ///< zlib: bytes per block before compression
  bool last_block_zero_when_full = true;  ///< zlib: VTK writes 0 for a whole last block, meshio its size
};

inline std::string vtu_base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t bits = 0;
    for (std::size_t k = 0; k < 3; ++k) bits = bits << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[bits >> (18 - 6 * k) & 63] : '=';
  }
  return out;
}

/// `v` as `bytes` bytes in the layout's byte order.
inline void vtu_put(std::string& out, std::uint64_t v, int bytes, bool big_endian) {
  for (int k = 0; k < bytes; ++k) {
    const int shift = 8 * (big_endian ? bytes - 1 - k : k);
    out += static_cast<char>(v >> shift & 0xff);
  }
}

inline int vtu_type_bytes(const std::string& type) {
  if (type == "Int8" || type == "UInt8") return 1;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
  return 8;
}

/// The array's values as the bytes of its type.
inline std::string vtu_raw_values(const VtuTestArray& a, bool big_endian) {
  std::string out;
  const int bytes = vtu_type_bytes(a.type);
  for (const double v : a.values) {
    std::uint64_t bits = 0;
    if (a.type == "Float64") bits = std::bit_cast<std::uint64_t>(v);
    else if (a.type == "Float32") bits = std::bit_cast<std::uint32_t>(static_cast<float>(v));
    else if (a.type == "UInt64") bits = static_cast<std::uint64_t>(v);
    else bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(v));
    vtu_put(out, bits, bytes, big_endian);
  }
  return out;
}

/// [header][data] of one binary array; `header` and `data` apart, for base64 encoded apart.
struct VtuTestBlock {
  std::string header, data;
};

inline VtuTestBlock vtu_block(const VtuTestArray& a, const VtuTestLayout& layout) {
  const std::string raw = vtu_raw_values(a, layout.big_endian);
  const int width = layout.uint64_header ? 8 : 4;
  VtuTestBlock b;
  if (!layout.zlib) {
    vtu_put(b.header, raw.size(), width, layout.big_endian);
    b.data = raw;
    return b;
  }
  const std::size_t blocks = (raw.size() + layout.block_size - 1) / layout.block_size;
  const std::size_t last = blocks == 0 ? 0 : raw.size() - (blocks - 1) * layout.block_size;
  vtu_put(b.header, blocks, width, layout.big_endian);
  vtu_put(b.header, layout.block_size, width, layout.big_endian);
  vtu_put(b.header, last == layout.block_size && layout.last_block_zero_when_full ? 0 : last, width, layout.big_endian);
  for (std::size_t k = 0; k < blocks; ++k) {
    const std::string piece = raw.substr(k * layout.block_size, layout.block_size);
    uLongf size = compressBound(piece.size());
    std::string z(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(piece.data()), piece.size(), 9) != Z_OK)
      throw std::runtime_error("compress2 failed");
    z.resize(size);
    vtu_put(b.header, z.size(), width, layout.big_endian);
    b.data += z;
  }
  return b;
}

inline std::string vtu_number(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

/// Writes the arrays' elements and gathers the appended section.
class VtuTestWriter {
 public:
  explicit VtuTestWriter(const VtuTestLayout& layout) : layout_(layout) {}

  std::string array(const VtuTestArray& a) {
    std::string t = "        <DataArray type=\"" + a.type + "\" Name=\"" + a.name + "\"";
    if (a.components != 1) t += " NumberOfComponents=\"" + std::to_string(a.components) + "\"";
    t += " format=\"" + layout_.format + "\"";
    if (layout_.format == "appended") {
      const VtuTestBlock b = vtu_block(a, layout_);
      t += " offset=\"" + std::to_string(appended_.size()) + "\"/>\n";
      appended_ += layout_.appended_base64 ? encoded(b) : b.header + b.data;
      return t;
    }
    t += ">\n          ";
    if (layout_.format == "binary") t += encoded(vtu_block(a, layout_));
    else
      for (std::size_t i = 0; i < a.values.size(); ++i) t += (i ? " " : "") + vtu_number(a.values[i]);
    return t + "\n        </DataArray>\n";
  }

  const std::string& appended() const { return appended_; }

 private:
  std::string encoded(const VtuTestBlock& b) const {
    return layout_.header_apart ? vtu_base64(b.header) + vtu_base64(b.data) : vtu_base64(b.header + b.data);
  }

  VtuTestLayout layout_;
  std::string appended_;
};

/// The file: PointData (empty), CellData, Points, Cells, as VTK orders them.
inline std::string vtu_test_text(const VtuTestContent& c, const VtuTestLayout& layout = {}) {
  VtuTestWriter w(layout);
  const auto points = c.number_of_points >= 0 ? c.number_of_points : static_cast<std::int64_t>(c.points.values.size() / 3);
  const auto cells = c.number_of_cells >= 0 ? c.number_of_cells : static_cast<std::int64_t>(c.types.values.size());
  std::string t = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
  t += layout.big_endian ? "BigEndian" : "LittleEndian";
  t += std::string("\" header_type=\"") + (layout.uint64_header ? "UInt64" : "UInt32") + "\"";
  if (layout.zlib) t += " compressor=\"vtkZLibDataCompressor\"";
  t += ">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" + std::to_string(points) + "\" NumberOfCells=\"" +
       std::to_string(cells) + "\">\n      <PointData>\n      </PointData>\n      <CellData>\n";
  for (const auto& a : c.cell_data) t += w.array(a);
  t += "      </CellData>\n      <Points>\n" + w.array(c.points) + "      </Points>\n      <Cells>\n";
  t += w.array(c.connectivity) + w.array(c.offsets) + w.array(c.types);
  t += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  if (layout.format == "appended")
    t += std::string("  <AppendedData encoding=\"") + (layout.appended_base64 ? "base64" : "raw") + "\">\n   _" + w.appended() +
         "\n  </AppendedData>\n";
  return t + "</VTKFile>\n";
}

}  // namespace meshswap::io::test
