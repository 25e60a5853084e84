#include "io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>

#include "io/mesh_file_error.hpp"

namespace meshswap::io::detail {
namespace {
std::atomic<unsigned> temp_counter{0};

std::filesystem::path directory_of(const std::filesystem::path& target) {
  return target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
}
}  // namespace

OutputFile::OutputFile(const std::filesystem::path& target) : target_(target) {
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    temp_ = directory_of(target) / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                                    std::to_string(temp_counter++));
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno != EEXIST) break;
  }
  if (fd_ < 0) fail("cannot create a file in directory '" + directory_of(target).string() + "'", errno);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temp_.c_str());
}

OutputFile& OutputFile::put_long(std::string_view text) {
  flush();
  for (std::size_t at = 0; at < text.size(); at += kFlushAt) {
    const auto part = text.substr(at, kFlushAt);
    std::memcpy(buffer_.get(), part.data(), part.size());
    used_ = part.size();
    flush();
  }
  return *this;
}

void OutputFile::flush() {
  std::size_t done = 0;
  while (done < used_) {
    const auto n = ::write(fd_, buffer_.get() + done, used_ - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot write '" + temp_.string() + "'", errno);
    done += static_cast<std::size_t>(n);
  }
  used_ = 0;
}

void OutputFile::finish() {
  if (finished_) return;
  flush();
  if (::fsync(fd_) != 0) fail("cannot write '" + temp_.string() + "'", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("cannot write '" + temp_.string() + "'", errno);
  finished_ = true;
}

void OutputFile::commit() {
  finish();
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) fail("cannot rename the finished file into place", errno);
  committed_ = true;
}

void OutputFile::refuse(const std::string& reason) const { throw MeshFileError(target_, reason); }

void OutputFile::fail(const std::string& what, int error) const {
  throw MeshFileError(target_, what + ": " + std::strerror(error));
}

}  // namespace meshswap::io::detail
