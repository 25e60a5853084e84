#pragma once
// OutputFile: text written to a temporary file beside the target, renamed onto the target by
// commit(); destroyed without commit (an error on the way), it removes the temporary, so a
// failed write leaves no output file (internal to io/). Errors are MeshFileError(target, why).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace meshswap::io::detail {

class OutputFile {
 public:
  explicit OutputFile(const std::filesystem::path& target);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  OutputFile& put(std::string_view text);
  OutputFile& put(std::int64_t value);
  OutputFile& put_double(double value);  ///< shortest text that reads back to the same bits
  void commit();
  /// Abandons the write: MeshFileError(target, reason).
  [[noreturn]] void refuse(const std::string& reason) const;

 private:
  void flush();
  [[noreturn]] void fail(const std::string& what, int error) const;

  std::filesystem::path target_;
  std::filesystem::path temp_;
  int fd_ = -1;
  std::string buffer_;
  bool committed_ = false;
};

}  // namespace meshswap::io::detail
