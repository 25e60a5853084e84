// VtuByteSource: raw or base64 bytes of a .vtu array, decoded on demand (vtu_bytes.hpp).
#include <cstring>

#include "io/mesh_file_error.hpp"
#include "io/text_format.hpp"
#include "io/vtu_bytes.hpp"

namespace meshswap::io::detail {
namespace {

/// The 6-bit value of a base64 character; -1 for a character that is not one.
int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

bool is_xml_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

}  // namespace

void VtuArrayPlace::fail(const std::string& reason) const { throw MeshFileError(file, label + ": " + reason); }

std::uint64_t VtuByteSource::bound() const {
  if (!base64_) return in_.size();
  return decoded_.size() + (in_.size() - pos_) / 4 * 3 + 2;
}

std::string_view VtuByteSource::first(std::uint64_t n, const char* what) {
  if (!base64_) {
    if (n > in_.size())
      place_.fail("truncated: " + std::string(what) + " needs " + std::to_string(n) + " bytes, but only " +
                  std::to_string(in_.size()) + " are there");
    return in_.substr(0, n);
  }
  while (decoded_.size() < n && decode_group()) {
  }
  if (decoded_.size() < n)
    place_.fail("truncated: " + std::string(what) + " needs " + std::to_string(n) + " bytes, but its base64 holds only " +
                std::to_string(decoded_.size()));
  return std::string_view(decoded_).substr(0, n);
}

bool VtuByteSource::decode_group() {
  int quad[4] = {0, 0, 0, 0};
  int n = 0, padding = 0;
  while (n < 4 && pos_ < in_.size()) {
    const char c = in_[pos_++];
    if (is_xml_space(c)) continue;
    if (c == '=') {
      if (n < 2) place_.fail("bad base64: '=' at character " + std::to_string(pos_ - 1) + " ends a group too early");
      ++padding, ++n;
      continue;
    }
    const int v = base64_value(c);
    if (v < 0 || padding > 0)
      place_.fail("bad base64: '" + excerpt(std::string_view(&c, 1)) + "' at character " + std::to_string(pos_ - 1));
    quad[n++] = v;
  }
  if (n == 0) return false;
  const int bytes = n - padding - 1;  // 2, 3 or 4 characters of data: 1, 2 or 3 bytes
  if (bytes < 1) place_.fail("bad base64: the text ends with a single character of a group");
  const std::uint32_t bits = static_cast<std::uint32_t>(quad[0] << 18 | quad[1] << 12 | quad[2] << 6 | quad[3]);
  for (int k = 0; k < bytes; ++k) decoded_.push_back(static_cast<char>(bits >> (16 - 8 * k) & 0xff));
  return true;
}

}  // namespace meshswap::io::detail
