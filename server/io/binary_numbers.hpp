#pragma once
// A number as a binary file stores it (internal to io/): its bytes in the file's order, a
// signed integer in two's complement, a real as IEEE float32 or float64. One decoding for
// the legacy VTK reader (always big-endian) and the .vtu reader (either order).
#include <bit>
#include <cstdint>

namespace meshswap::io::detail {

/// The unsigned value of the `bytes` bytes (1 to 8) at p, the most significant first if
/// big_endian.
inline std::uint64_t unsigned_bits(const unsigned char* p, int bytes, bool big_endian) {
  std::uint64_t v = 0;
  for (int k = 0; k < bytes; ++k) v = v << 8 | p[big_endian ? k : bytes - 1 - k];
  return v;
}

/// The signed value of the low `bytes` bytes of `bits`, a two's-complement pattern.
inline std::int64_t sign_extended(std::uint64_t bits, int bytes) {
  const int unused = 64 - 8 * bytes;
  return static_cast<std::int64_t>(bits << unused) >> unused;
}

/// `bits` as a number: a float32 or float64 if real (4 or 8 bytes), else an integer of
/// `bytes` bytes, signed or not.
inline double number_of_bits(std::uint64_t bits, int bytes, bool real, bool is_signed) {
  if (real) return bytes == 4 ? static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(bits))) : std::bit_cast<double>(bits);
  return is_signed ? static_cast<double>(sign_extended(bits, bytes)) : static_cast<double>(bits);
}

}  // namespace meshswap::io::detail
