#include "spawned_server.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "remote_run.hpp"

namespace meshswap::cli {

std::filesystem::path server_beside_this_program() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path() / "meshswap-server";
}

SpawnedServer::SpawnedServer(const std::filesystem::path& server, const std::string& db) {
  std::string pattern = (std::filesystem::temp_directory_path() / "meshswap-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw ServerUnreachable("cannot make a directory for the server's socket");
  dir_ = pattern;
  address_ = "unix:" + (dir_ / "server.sock").string();
  int out[2];
  if (pipe(out) != 0) throw ServerUnreachable("pipe: " + std::string(std::strerror(errno)));
  pid_ = fork();
  if (pid_ == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    close(out[1]);
    execl(server.c_str(), server.c_str(), "--listen", address_.c_str(), "--db", db.c_str(), static_cast<char*>(nullptr));
    std::fprintf(stderr, "meshswap: cannot run %s: %s\n", server.c_str(), std::strerror(errno));
    _exit(127);
  }
  close(out[1]);
  if (pid_ < 0) {
    close(out[0]);
    throw ServerUnreachable("fork: " + std::string(std::strerror(errno)));
  }
  wait_until_listening(out[0]);
}

// The server prints "listening on ..." once it accepts connections; up to 30 s for it.
void SpawnedServer::wait_until_listening(int from_child) {
  std::string said;
  char buffer[256];
  pollfd p{from_child, POLLIN, 0};
  while (said.find('\n') == std::string::npos && poll(&p, 1, 30000) > 0) {
    const ssize_t n = read(from_child, buffer, sizeof buffer);
    if (n <= 0) break;
    said.append(buffer, static_cast<std::size_t>(n));
  }
  close(from_child);
  if (said.rfind("listening on ", 0) != 0) {
    throw ServerUnreachable("the spawned meshswap-server did not start listening");
  }
}

SpawnedServer::~SpawnedServer() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

// /proc/PID/stat: after the command's ')' come the fields from the 3rd on; utime and stime
// are the 14th and 15th, in clock ticks.
double SpawnedServer::cpu_seconds() const {
  std::ifstream in("/proc/" + std::to_string(pid_) + "/stat");
  const std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto end_of_name = stat.rfind(')');
  if (end_of_name == std::string::npos) return 0;
  std::istringstream fields(stat.substr(end_of_name + 1));
  std::string skipped;
  for (int field = 3; field < 14; ++field) fields >> skipped;
  double user = 0, system = 0;
  fields >> user >> system;
  return (user + system) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

}  // namespace meshswap::cli
