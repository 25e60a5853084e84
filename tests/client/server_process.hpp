#pragma once
// Real processes for the remote tests: a meshswap-server on a private Unix socket, and a
// meshswap client started in the background, each killable at any moment.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "run_cli.hpp"

namespace meshswap::testing {

/// A child running `argv` with stdout and stderr to files; killed (SIGKILL) if still running
/// when destroyed.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::filesystem::path& out, const std::filesystem::path& err) {
    pid_ = fork();
    if (pid_ == 0) {
      std::freopen(out.c_str(), "w", stdout);
      std::freopen(err.c_str(), "w", stderr);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  /// A child forked by the caller.
  explicit Child(pid_t pid) : pid_(pid) {}
  ~Child() {
    if (pid_ > 0 && !done_) {
      kill(pid_, SIGKILL);
      wait();
    }
  }
  void signal(int sig) { kill(pid_, sig); }
  /// The exit code, or 128 + the signal that ended it.
  int wait() {
    if (!done_) {
      int status = 0;
      waitpid(pid_, &status, 0);
      code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      done_ = true;
    }
    return code_;
  }
  bool running() {
    if (done_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == 0) return true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    done_ = true;
    return false;
  }

 private:
  pid_t pid_ = -1;
  bool done_ = false;
  int code_ = -1;
};

/// meshswap-server on dir/server.sock; returns once it listens (or has given up: see
/// listening()). Each one writes its own dir/server-K.out and .err.
class ServerProcess {
 public:
  explicit ServerProcess(const TempDir& dir, const std::vector<std::string>& extra = {})
      : socket_((dir / "server.sock").string()), out_(dir / ("server-" + std::to_string(next_number()) + ".out")) {
    std::vector<std::string> argv{MESHSWAP_SERVER_BINARY, "--listen", "unix:" + socket_};
    argv.insert(argv.end(), extra.begin(), extra.end());
    err_ = out_;
    err_.replace_extension(".err");
    child_ = std::make_unique<Child>(argv, out_, err_);
    // Up to a minute: a server built with sanitizers loads a large --mesh slowly.
    for (int i = 0; i < 3000 && slurp(out_).find("listening on") == std::string::npos; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  bool listening() const { return slurp(out_).find("listening on unix:" + socket_) != std::string::npos; }
  std::string address() const { return "unix:" + socket_; }
  std::string errors() const { return slurp(err_); }
  const std::string& socket() const { return socket_; }
  Child& child() { return *child_; }

 private:
  static int next_number() {
    static int n = 0;
    return n++;
  }

  std::string socket_;
  std::filesystem::path out_, err_;
  std::unique_ptr<Child> child_;
};

}  // namespace meshswap::testing
