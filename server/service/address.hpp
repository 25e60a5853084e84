#pragma once
// Listening and connecting addresses of meshswap-server:
//   unix:PATH            a Unix socket (created owner-only; a stale socket file is replaced)
//   tcp:PORT             TCP on the loopback interface, 127.0.0.1
//   tcp:HOST:PORT        TCP on HOST, given explicitly (0.0.0.0 exposes the server to the network)
#include <stdexcept>
#include <string>

namespace meshswap::service {

struct Address {
  enum class Kind { unix_socket, tcp } kind = Kind::unix_socket;
  std::string path;  // unix
  std::string host;  // tcp
  int port = 0;      // tcp; 0: any free port

  /// The address in kj's network syntax ("unix:PATH", "HOST:PORT").
  std::string kj_address() const;
  /// As written by the user (the syntax above).
  std::string text() const;
};

class AddressError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws AddressError naming the address and what is wrong with it.
Address parse_address(const std::string& text);

/// Before listening on a Unix socket: a socket file nobody listens on is removed; a live
/// one, or a file that is not a socket, is an AddressError.
void clear_stale_socket(const std::string& path);

}  // namespace meshswap::service
