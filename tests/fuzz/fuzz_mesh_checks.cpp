// What read_mesh does after gmsh has produced a mesh (io::detail::checked_mesh_data: shape,
// indices, coordinates, re-orientation, cell and facet checks, the inferred classification,
// validate_mesh_data), then the database built from the result (api::read_database's last
// step), on a small MeshData decoded from the input:
//
//   byte 0       flags: bit 0 dim (0: 2D, 1: 3D), bit 1 list facets, bit 2 lower elements,
//                bit 3 z != 0 allowed in 2D, bits 4-5 which model entities exist
//   byte 1       exponent: coordinates are int8 values scaled by 2^(4 * (int8) byte)
//   byte 2       vertex count (mod 40), then 2 or 3 bytes per vertex (int8; -128 is NaN,
//                127 is infinity)
//   next         cell count (mod 64), then per cell dim+1 vertex bytes (mod count + 2, so
//                some name no vertex) and a classification byte; then facets, lower
//                elements the same way when their flag is set
// Oracles: the only exception is MeshFileError; a returned mesh passes validate_mesh_data
// again and builds a database without a DbError (from_mesh_data's precondition holds).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>

#include "db/convert.hpp"
#include "db/error.hpp"
#include "io/mesh_io.hpp"
#include "io/validate_steps.hpp"

namespace {
using namespace meshswap;

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t next() { return pos_ < size_ ? data_[pos_++] : 0; }
  bool empty() const { return pos_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

double coordinate(std::uint8_t byte, int exponent) {
  const auto v = static_cast<std::int8_t>(byte);
  if (v == -128) return std::numeric_limits<double>::quiet_NaN();
  if (v == 127) return std::numeric_limits<double>::infinity();
  return std::ldexp(static_cast<double>(v), exponent);
}

/// A model reference from one byte: mostly the dimension asked for, tags 1..3.
io::ModelRef model_ref(std::uint8_t byte, int dim) {
  const int d = (byte & 0xc0) == 0xc0 ? (byte >> 4) % 4 : dim;
  return {d, 1 + (byte & 3) % 3};
}

io::MeshData decode(Bytes& in) {
  io::MeshData m;
  const std::uint8_t flags = in.next();
  m.dim = flags & 1 ? 3 : 2;
  const int exponent = 4 * static_cast<std::int8_t>(in.next());
  const std::size_t vertices = in.next() % 40;
  for (std::size_t v = 0; v < vertices; ++v) {
    m.xyz.push_back(coordinate(in.next(), exponent));
    m.xyz.push_back(coordinate(in.next(), exponent));
    m.xyz.push_back(m.dim == 3 || flags & 8 ? coordinate(in.next(), exponent) : 0.0);
    m.vertex_class.push_back(model_ref(in.next(), m.dim));
  }
  const auto vertex = [&] { return static_cast<std::uint32_t>(in.next() % (vertices + 2)); };
  const std::size_t cells = in.next() % 64;
  for (std::size_t c = 0; c < cells && !in.empty(); ++c) {
    for (int k = 0; k <= m.dim; ++k) m.cells.push_back(vertex());
    m.cell_class.push_back(model_ref(in.next(), m.dim));
  }
  if (flags & 2) {
    const std::size_t facets = in.next() % 32;
    for (std::size_t f = 0; f < facets && !in.empty(); ++f) {
      for (int k = 0; k < m.dim; ++k) m.facets.push_back(vertex());
      m.facet_class.push_back(model_ref(in.next(), m.dim - 1));
    }
  }
  if (flags & 4) {
    for (int dim = 0; dim < m.dim - 1; ++dim) {
      io::LowerElements lower{dim, {}, {}};
      const std::size_t n = in.next() % 8;
      for (std::size_t e = 0; e < n && !in.empty(); ++e) {
        for (int k = 0; k <= dim; ++k) lower.vertices.push_back(vertex());
        lower.classes.push_back(model_ref(in.next(), dim));
      }
      m.lower.push_back(std::move(lower));
    }
  }
  // The model: every (d, 1..3) for d <= dim, some left out by the flags.
  const int model = (flags >> 4) & 3;
  for (int d = 0; d <= m.dim; ++d)
    for (int tag = 1; tag <= 3; ++tag) {
      if (model == 1 && tag == 3) continue;
      if (model == 2 && d < m.dim) continue;
      io::ModelEntity e{{d, tag}, "", {}};
      if (d > 0 && model != 3) e.boundary_tags = {1, 2};
      m.model.push_back(std::move(e));
    }
  return m;
}

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_mesh_checks: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  io::MeshData mesh = decode(in);
  io::MeshData checked;
  try {
    io::ReadReport report;
    checked = io::detail::checked_mesh_data(std::move(mesh), "fuzz", &report);
  } catch (const io::MeshFileError&) {
    return 0;
  }
  try {
    io::validate_mesh_data(checked, "fuzz (checked)");
  } catch (const io::MeshFileError& e) {
    finding("a checked mesh fails validate_mesh_data", e.what());
  }
  try {
    // problems() may find what io's checks do not look for (two cells folded over on the same
    // side of their shared facet): read_database turns that into a MeshFileError.
    const db::MeshDb db = db::from_mesh_data(checked);
    (void)db.problems();
  } catch (const db::DbError& e) {
    finding("a checked mesh does not build a database", e.what());
  }
  return 0;
}
