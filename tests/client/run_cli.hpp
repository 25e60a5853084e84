#pragma once
// Runs the meshswap binary as a child process and captures what a user would see.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace meshswap::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh, empty directory for one test, removed with the object.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("meshswap-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// A shell command's exit code (-1 if it did not exit), standard output and standard error.
inline CliResult run_shell(const std::string& command) {
  static TempDir scratch;
  const auto out = scratch / "stdout", err = scratch / "stderr";
  const int status = std::system((command + " >'" + out.string() + "' 2>'" + err.string() + "'").c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// args are appended to the binary's path as they are (the caller quotes them); shell_prefix,
/// when given, runs before the binary in the same shell (say "ulimit -v N && ").
inline CliResult run_cli(const std::string& args, const std::string& shell_prefix = "") {
  return run_shell(shell_prefix + "'" + MESHSWAP_BINARY + "' " + args);
}

}  // namespace meshswap::testing
