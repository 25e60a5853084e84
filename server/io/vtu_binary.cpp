// vtu_data_bytes: a binary .vtu array's header read, its data found or decompressed (the
// layouts of vtu_arrays.hpp).
#include <zlib.h>

#include <algorithm>
#include <climits>
#include <vector>

#include "io/binary_numbers.hpp"
#include "io/vtu_arrays.hpp"
#include "io/vtu_bytes.hpp"

namespace meshswap::io::detail {
namespace {

/// The header's values [0, count), read from the source's first bytes.
std::vector<std::uint64_t> header_values(VtuByteSource& source, const VtuEncoding& encoding, std::uint64_t count) {
  const auto width = static_cast<std::uint64_t>(encoding.header_bytes);
  const std::string_view bytes = source.first(count * width, "its header");
  std::vector<std::uint64_t> values;
  values.reserve(count);
  for (std::uint64_t k = 0; k < count; ++k)
    values.push_back(unsigned_bits(reinterpret_cast<const unsigned char*>(bytes.data() + k * width), encoding.header_bytes,
                                  encoding.big_endian));
  return values;
}

/// One zlib stream, `in`, inflated onto the end of `out`; it must give exactly `size` bytes.
/// `out` grows with what zlib gives (1 MiB at a time), not by what the header claims.
/// Returns why it cannot be inflated; empty if it was.
std::string inflate_block(std::string_view in, std::uint64_t size, std::string& out) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return "zlib cannot start";
  const std::size_t start = out.size();
  std::size_t fed = 0;
  std::string why;
  for (;;) {
    if (z.avail_in == 0 && fed < in.size()) {
      const std::size_t n = std::min<std::size_t>(in.size() - fed, UINT_MAX);
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data() + fed));
      z.avail_in = static_cast<uInt>(n);
      fed += n;
    }
    const std::uint64_t produced = out.size() - start;
    // Room for the rest, at most 1 MiB; one byte more once all is there, to see that the
    // stream ends.
    const std::size_t room = produced < size ? static_cast<std::size_t>(std::min<std::uint64_t>(size - produced, 1 << 20)) : 1;
    out.resize(out.size() + room);
    z.next_out = reinterpret_cast<Bytef*>(out.data() + out.size() - room);
    z.avail_out = static_cast<uInt>(room);
    const int rc = inflate(&z, Z_NO_FLUSH);
    out.resize(out.size() - z.avail_out);
    if (out.size() - start > size) {
      why = "it decompresses to more than the " + std::to_string(size) + " bytes its header declares";
      break;
    }
    if (rc == Z_STREAM_END) {
      if (out.size() - start < size)
        why = "it decompresses to " + std::to_string(out.size() - start) + " bytes, not the " + std::to_string(size) +
              " its header declares";
      break;
    }
    if (rc == Z_BUF_ERROR && z.avail_in == 0 && fed < in.size()) continue;  // more input to give
    if (rc == Z_BUF_ERROR) {
      why = "its zlib stream is cut short";
      break;
    }
    if (rc != Z_OK) {
      why = std::string("zlib cannot decompress it: ") + (z.msg ? z.msg : "error " + std::to_string(rc));
      break;
    }
  }
  inflateEnd(&z);
  return why;
}

std::string_view uncompressed_data(VtuByteSource& source, const VtuEncoding& encoding,
                                   const std::function<void(std::uint64_t)>& check_size, const VtuArrayPlace& place) {
  const std::uint64_t size = header_values(source, encoding, 1)[0];
  check_size(size);
  const auto header = static_cast<std::uint64_t>(encoding.header_bytes);
  if (size > source.bound() - header)  // bound() >= header: the header was read
    place.fail("truncated: its header declares " + std::to_string(size) + " bytes of data, more than the file holds");
  return source.first(header + size, "the data its header declares").substr(header);
}

std::string_view zlib_data(VtuByteSource& source, const VtuEncoding& encoding, std::string& storage,
                           const std::function<void(std::uint64_t)>& check_size, const VtuArrayPlace& place) {
  const auto width = static_cast<std::uint64_t>(encoding.header_bytes);
  const std::vector<std::uint64_t> head = header_values(source, encoding, 3);
  const std::uint64_t blocks = head[0], block_size = head[1], last_size = head[2];
  if (blocks > source.bound() / width)
    place.fail("truncated: its zlib header declares " + std::to_string(blocks) + " blocks, more than the file holds sizes for");
  if (last_size > block_size)
    place.fail("its zlib header declares a last block of " + std::to_string(last_size) + " bytes, larger than its blocks of " +
               std::to_string(block_size));
  // Every block holds block_size bytes but the last, which holds last_size if that is not 0.
  auto size_of = [&](std::uint64_t b) { return b + 1 == blocks && last_size != 0 ? last_size : block_size; };
  if (blocks > 0 && block_size > 0 && blocks - 1 > (UINT64_MAX - size_of(blocks - 1)) / block_size)
    place.fail("its zlib header declares more bytes than a file can hold");
  check_size(blocks == 0 ? 0 : (blocks - 1) * block_size + size_of(blocks - 1));

  const std::vector<std::uint64_t> header = header_values(source, encoding, 3 + blocks);
  std::uint64_t compressed = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    compressed += header[3 + b];
    if (header[3 + b] > source.bound() || compressed > source.bound())
      place.fail("truncated: its zlib header declares " + std::to_string(compressed) + " or more compressed bytes, more than the file holds");
  }
  const std::uint64_t header_bytes = (3 + blocks) * width;
  const std::string_view all = source.first(header_bytes + compressed, "the compressed blocks its header declares");
  storage.clear();
  std::uint64_t at = header_bytes;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::string why = inflate_block(all.substr(at, header[3 + b]), size_of(b), storage);
    if (!why.empty()) place.fail("block " + std::to_string(b) + " of its zlib data: " + why);
    at += header[3 + b];
  }
  return storage;
}

}  // namespace

std::string_view vtu_data_bytes(VtuByteSource& source, const VtuEncoding& encoding, std::string& storage,
                                const std::function<void(std::uint64_t)>& check_size, const VtuArrayPlace& place) {
  return encoding.zlib ? zlib_data(source, encoding, storage, check_size, place)
                       : uncompressed_data(source, encoding, check_size, place);
}

}  // namespace meshswap::io::detail
