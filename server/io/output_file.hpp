#pragma once
// OutputFile: text written to a temporary file beside the target, renamed onto the target by
// commit(); destroyed without commit (an error on the way), it removes the temporary, so a
// failed write leaves no output file (internal to io/). Errors are MeshFileError(target, why).
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>

namespace meshswap::io::detail {

class OutputFile {
 public:
  explicit OutputFile(const std::filesystem::path& target);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // The puts are inline: a writer makes one per number, 10^8 of them for 10^7 tets.
  OutputFile& put(std::string_view text) {
    if (text.size() > kRoom) return put_long(text);
    make_room();
    std::memcpy(buffer_.get() + used_, text.data(), text.size());
    used_ += text.size();
    return *this;
  }
  OutputFile& put(std::int64_t value) { return put_number(value); }
  /// A number's bytes as this machine holds them (a binary file's).
  template <class Number>
  OutputFile& put_bytes(Number value) {
    static_assert(std::is_arithmetic_v<Number> && sizeof(Number) <= kRoom);
    make_room();
    std::memcpy(buffer_.get() + used_, &value, sizeof(Number));
    used_ += sizeof(Number);
    return *this;
  }
  /// The shortest text that reads back to the same bits.
  OutputFile& put_double(double value) { return put_number(value); }
  /// Writes what is left and closes the temporary, which stays beside the target until
  /// commit() (or the destructor) — so that several files can be finished first and put in
  /// place together.
  void finish();
  /// finish(), then renames the temporary onto the target.
  void commit();
  /// Abandons the write: MeshFileError(target, reason).
  [[noreturn]] void refuse(const std::string& reason) const;

 private:
  static constexpr std::size_t kFlushAt = std::size_t{1} << 20;
  static constexpr std::size_t kRoom = 64;  ///< past kFlushAt: more than any number's text

  /// Invariant after it: used_ + kRoom <= the buffer's size.
  void make_room() {
    if (used_ >= kFlushAt) flush();
  }
  OutputFile& put_long(std::string_view text);
  template <class Number>
  OutputFile& put_number(Number value) {
    make_room();
    used_ = static_cast<std::size_t>(std::to_chars(buffer_.get() + used_, buffer_.get() + used_ + kRoom, value).ptr - buffer_.get());
    return *this;
  }
  void flush();
  [[noreturn]] void fail(const std::string& what, int error) const;

  std::filesystem::path target_;
  std::filesystem::path temp_;
  int fd_ = -1;
  std::unique_ptr<char[]> buffer_ = std::make_unique_for_overwrite<char[]>(kFlushAt + kRoom);
  std::size_t used_ = 0;  ///< bytes of buffer_ not yet written
  bool finished_ = false;
  bool committed_ = false;
};

}  // namespace meshswap::io::detail
