#include "service/address.hpp"

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace meshswap::service {

std::string Address::kj_address() const {
  return kind == Kind::unix_socket ? "unix:" + path : host + ":" + std::to_string(port);
}

std::string Address::text() const {
  return kind == Kind::unix_socket ? "unix:" + path : "tcp:" + host + ":" + std::to_string(port);
}

namespace {

int parse_port(const std::string& text, const std::string& whole) {
  std::size_t used = 0;
  int port = -1;
  try {
    port = std::stoi(text, &used);
  } catch (const std::exception&) {
  }
  if (used != text.size() || port < 0 || port > 65535) {
    throw AddressError("address '" + whole + "': '" + text + "' is not a port (0..65535)");
  }
  return port;
}

}  // namespace

Address parse_address(const std::string& text) {
  Address a;
  if (text.rfind("unix:", 0) == 0) {
    a.path = text.substr(5);
    if (a.path.empty()) throw AddressError("address '" + text + "': no socket path");
    if (a.path.size() >= sizeof(sockaddr_un::sun_path)) {
      throw AddressError("address '" + text + "': the socket path is longer than a Unix socket allows");
    }
    return a;
  }
  if (text.rfind("tcp:", 0) == 0) {
    a.kind = Address::Kind::tcp;
    const std::string rest = text.substr(4);
    const std::size_t colon = rest.rfind(':');
    a.host = colon == std::string::npos ? "127.0.0.1" : rest.substr(0, colon);
    a.port = parse_port(colon == std::string::npos ? rest : rest.substr(colon + 1), text);
    if (a.host.empty()) throw AddressError("address '" + text + "': empty host");
    return a;
  }
  throw AddressError("address '" + text + "': expected unix:PATH, tcp:PORT or tcp:HOST:PORT");
}

void clear_stale_socket(const std::string& path) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) return;  // nothing there
  if (!S_ISSOCK(st.st_mode)) throw AddressError(path + ": exists and is not a socket; not replacing it");
  const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path.c_str(), sizeof addr.sun_path - 1);
  const bool live = connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  close(fd);
  if (live) throw AddressError(path + ": another server is listening there");
  if (unlink(path.c_str()) != 0) throw AddressError(path + ": cannot remove the stale socket: " + std::strerror(errno));
}

}  // namespace meshswap::service
