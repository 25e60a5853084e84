#pragma once
// SpawnedServer: a meshswap-server child process on a private Unix socket, for
// `meshswap swap --linkage remote --spawn-server`. Started by the constructor (which returns
// once the server listens), stopped by the destructor (SIGTERM, then wait).
#include <sys/types.h>

#include <filesystem>
#include <string>

namespace meshswap::cli {

class SpawnedServer {
 public:
  /// server: the meshswap-server binary, serving database `db` (its --db: ours, cgal).
  /// Throws ServerUnreachable if it does not come up.
  explicit SpawnedServer(const std::filesystem::path& server, const std::string& db = "ours");
  ~SpawnedServer();
  SpawnedServer(const SpawnedServer&) = delete;
  SpawnedServer& operator=(const SpawnedServer&) = delete;

  /// Where to connect ("unix:PATH").
  const std::string& address() const { return address_; }
  /// The CPU seconds (user and system) the server has used so far, to the kernel's tick.
  double cpu_seconds() const;

 private:
  void wait_until_listening(int from_child);

  std::filesystem::path dir_;
  std::string address_;
  pid_t pid_ = -1;
};

/// The meshswap-server binary beside this executable.
std::filesystem::path server_beside_this_program();

}  // namespace meshswap::cli
