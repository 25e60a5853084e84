// meshswap-server against faults it does not cause: clients that send garbage instead of Cap'n
// Proto messages, a hundred clients one after another (its memory must stay flat), and the
// security of its listening sockets (owner-only Unix socket whatever the umask; tcp:PORT on
// the loopback interface only, as the kernel reports it).
#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>

#include <capnp/ez-rpc.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <random>
#include <regex>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "server_process.hpp"
#include "service.glue.hpp"

namespace meshswap::testing {
namespace {

using namespace std::chrono_literals;

/// meshswap-server started here (so its pid is known), with `mask` as its umask.
struct Server {
  Server(const TempDir& dir, const std::string& listen, mode_t mask = 022)
      : out(dir / ("server-" + std::to_string(++count) + ".out")), err(dir / ("server-" + std::to_string(count) + ".err")) {
    pid = fork();
    if (pid == 0) {
      umask(mask);
      std::freopen(out.c_str(), "w", stdout);
      std::freopen(err.c_str(), "w", stderr);
      execl(MESHSWAP_SERVER_BINARY, MESHSWAP_SERVER_BINARY, "--listen", listen.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    child = std::make_unique<Child>(pid);
    for (int i = 0; i < 500 && slurp(out).find('\n') == std::string::npos; ++i) std::this_thread::sleep_for(10ms);
    said = slurp(out);
  }
  bool listening() const { return said.starts_with("listening on "); }
  /// VmRSS of the server, in KiB, from /proc.
  long rss_kib() const {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    for (std::string line; std::getline(status, line);)
      if (line.starts_with("VmRSS:")) return std::stol(line.substr(6));
    ADD_FAILURE() << "no VmRSS for the server";
    return 0;
  }

  static inline int count = 0;
  std::filesystem::path out, err;
  pid_t pid = -1;
  std::unique_ptr<Child> child;
  std::string said;
};

// ---- raw bytes on the server's socket ----------------------------------------------------

int connect_unix(const std::string& path) {
  const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ADD_FAILURE() << "cannot connect to " << path << ": " << std::strerror(errno);
    close(fd);
    return -1;
  }
  return fd;
}

void send_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const auto n = send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return;  // the server may close while we still send: that is what we want
    done += static_cast<std::size_t>(n);
  }
}

/// True if the server closes the connection within `limit` (whatever it sends first, say a
/// Cap'n Proto Abort message, is read and dropped).
bool closed_by_server(int fd, std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  char buffer[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    const auto n = recv(fd, buffer, sizeof buffer, 0);
    if (n == 0 || (n < 0 && errno == ECONNRESET)) return true;
    if (n < 0 && errno != EINTR) return true;
  }
}

std::string words(std::initializer_list<std::uint32_t> halves) {
  std::string s;
  for (const std::uint32_t h : halves) s.append(reinterpret_cast<const char*>(&h), 4);
  return s;
}

std::string random_bytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (auto& c : s) c = static_cast<char>(rng() & 0xff);
  return s;
}

/// The server answers a well-behaved client: a mesh of its own, with a root set.
void expect_serves_a_client(const TempDir& dir) {
  capnp::EzRpcClient client("unix:" + (dir / "server.sock").string());
  idl::glue::ServiceStub service(client.getMain<idl::Service>(), client.getWaitScope());
  std::shared_ptr<idl::glue::MeshApi> mesh;
  std::shared_ptr<idl::glue::ModelApi> model;
  std::shared_ptr<idl::glue::RelationsApi> relations;
  service.newMesh(3, mesh, model, relations);
  EXPECT_NE(mesh->getRootSet(), 0u);
}

struct Garbage {
  const char* what;
  std::string bytes;
};

/// Stream framing (capnp/serialize.h): a word of (segment count - 1, size of segment 0 in
/// words), more sizes, padding to a word, then the segments.
std::vector<Garbage> garbage() {
  return {
      {"64 KiB of random bytes", random_bytes(65536, 7)},
      {"random bytes after a plausible one-segment header", words({0, 8}) + random_bytes(64, 8)},
      {"a frame header claiming one segment of 2^32 - 1 words (32 GiB)", words({0, 0xffffffffu}) + random_bytes(4096, 9)},
      {"a frame header claiming 2^32 segments", words({0xffffffffu, 1}) + random_bytes(4096, 10)},
      {"a frame header claiming 600 segments of 1 GiB each", [] {
         std::string s = words({599});
         for (int i = 0; i < 600; ++i) s += words({1u << 27});
         return s;
       }()},
      {"a frame of 8 MiB + 1 words, one more than the 64 MiB limit, announced", words({0, (1u << 23) + 1}) + std::string(8192, '\0')},
      {"an HTTP request", "GET / HTTP/1.1\r\nHost: localhost\r\n\r\n"},
  };
}

TEST(Faults, GarbageBytesGetTheClientDisconnectedAndTheServerServesTheNext) {
  TempDir dir;
  Server server(dir, "unix:" + (dir / "server.sock").string());
  ASSERT_TRUE(server.listening()) << server.said << slurp(server.err);
  const long rss_before = server.rss_kib();
  for (const Garbage& g : garbage()) {
    const int fd = connect_unix((dir / "server.sock").string());
    ASSERT_GE(fd, 0);
    send_all(fd, g.bytes);
    EXPECT_TRUE(closed_by_server(fd, 5000ms)) << g.what << ": the server did not close the connection";
    close(fd);
    ASSERT_TRUE(server.child->running()) << g.what << ": the server died: " << slurp(server.err);
    expect_serves_a_client(dir);
  }
  const long rss_after = server.rss_kib();
  std::cout << "server VmRSS before the garbage " << rss_before << " KiB, after " << rss_after << " KiB\n";
  EXPECT_LT(rss_after - rss_before, 16 * 1024) << "a lying frame header must not make the server allocate what it claims";
}

TEST(Faults, ATruncatedFrameThenEndOfStreamIsADisconnection) {
  TempDir dir;
  Server server(dir, "unix:" + (dir / "server.sock").string());
  ASSERT_TRUE(server.listening()) << server.said;
  const int fd = connect_unix((dir / "server.sock").string());
  ASSERT_GE(fd, 0);
  send_all(fd, words({0, 16}) + std::string(5 * 8, '\0'));  // 16 words announced, 5 sent
  shutdown(fd, SHUT_WR);
  EXPECT_TRUE(closed_by_server(fd, 5000ms));
  close(fd);
  EXPECT_TRUE(server.child->running()) << slurp(server.err);
  expect_serves_a_client(dir);
}

TEST(Faults, AClientStuckInAHalfSentFrameDoesNotHoldUpTheOthers) {
  TempDir dir;
  const auto in = dir / "hole.msh", native = dir / "native.msh", remote = dir / "remote.msh";
  ASSERT_EQ(run_cli("generate hole '" + in.string() + "'").exit_code, 0);
  ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + native.string() + "'").exit_code, 0);
  Server server(dir, "unix:" + (dir / "server.sock").string());
  ASSERT_TRUE(server.listening()) << server.said;
  const int stuck = connect_unix((dir / "server.sock").string());
  ASSERT_GE(stuck, 0);
  send_all(stuck, words({0, 1000}) + std::string(100, '\0'));  // and then nothing more
  const CliResult r = run_cli("swap '" + in.string() + "' '" + remote.string() + "' --linkage remote --connect unix:" +
                              (dir / "server.sock").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(slurp(remote) == slurp(native)) << "a remote swap gives the native output";
  close(stuck);
  EXPECT_TRUE(server.child->running());
}

// ---- a hundred clients in a row ------------------------------------------------------------

TEST(Faults, AHundredClientsInARowLeaveTheServersMemoryFlat) {
  TempDir dir;
  const auto in = dir / "hole.msh", native = dir / "native.msh";
  ASSERT_EQ(run_cli("generate hole '" + in.string() + "'").exit_code, 0);
  ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + native.string() + "'").exit_code, 0);
  const std::string expected = slurp(native);
  // The server with glibc's own malloc settings: its huge-page heap (huge_page_heap.hpp) keeps
  // what is freed for reuse, and its resident size drifts up as that reuse touches more of
  // it, whether or not anything leaks. With the defaults the resident size follows what is
  // live: flat to ~0.1 MiB over 300 clients, and up ~0.45 MiB over these 90 with gmsh started
  // again for each client (~5 KiB a client, gmsh's own leak; the server now keeps it started).
  // glibc's thresholds pinned too: by default the bar for mapping a block on its own rises to
  // the largest block freed, so the writer's 1 MiB buffer moves into the heap after the first
  // client and the heap's top then holds it or gives it back as neighbours come and go: a
  // ~1.1 MiB step in the resident size that stayed for 40 clients on one run. Pinned (which
  // also stops the bar moving), a block over 128 KiB is mapped and unmapped on its own and a
  // free top over 128 KiB goes back, so what stays resident is what is live.
  const std::vector<std::pair<const char*, const char*>> malloc_settings{
      {"MESHSWAP_MALLOC_DEFAULTS", "1"}, {"MALLOC_MMAP_THRESHOLD_", "131072"}, {"MALLOC_TRIM_THRESHOLD_", "131072"}};
  for (const auto& [name, value] : malloc_settings) setenv(name, value, 1);
  Server server(dir, "unix:" + (dir / "server.sock").string());
  for (const auto& [name, value] : malloc_settings) unsetenv(name);
  ASSERT_TRUE(server.listening()) << server.said;
  const long at_start = server.rss_kib();
  std::map<int, long> rss;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 1; k <= 100; ++k) {
    const auto out = dir / "out.msh";
    const CliResult r = run_cli("swap '" + in.string() + "' '" + out.string() + "' --linkage remote --connect unix:" +
                                (dir / "server.sock").string());
    ASSERT_EQ(r.exit_code, 0) << "client " << k << ": " << r.err;
    ASSERT_TRUE(slurp(out) == expected) << "client " << k << " got another mesh";
    std::filesystem::remove(out);
    if (k % 5 == 0) rss[k] = server.rss_kib();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "100 remote swaps of the Hole mesh in " << seconds << " s; server VmRSS (KiB): start " << at_start;
  for (const auto& [k, kib] : rss) std::cout << ", after " << k << " " << kib;
  std::cout << "\n";
  // The least of five samples at each end: a leak raises every sample, while a block the
  // allocator happens to hold when one sample is taken (the writer's 1 MiB buffer, at the top
  // of the heap or given back) moves one sample by ~1 MiB either way, and the samples of a
  // flat server swing by ~0.35 MiB on a loaded machine.
  const long early = std::min({rss[10], rss[15], rss[20], rss[25], rss[30]}),
             late = std::min({rss[80], rss[85], rss[90], rss[95], rss[100]});
  const long growth = late - early;
  RecordProperty("rss_kib_after_10", static_cast<int>(rss[10]));
  RecordProperty("rss_kib_after_100", static_cast<int>(rss[100]));
  // The bound: 256 KiB over the ~70 clients between the windows (under 4 KiB a client).
  EXPECT_LT(growth, 256) << "the server grew by " << growth << " KiB from clients 10-30 to clients 80-100";
  EXPECT_TRUE(server.child->running());
}

// ---- the listening sockets -------------------------------------------------------------------

TEST(Faults, TheUnixSocketIsOwnerOnlyWhateverTheUmask) {
  TempDir dir;
  Server server(dir, "unix:" + (dir / "server.sock").string(), 0);  // umask 0: would be rwxrwxrwx
  ASSERT_TRUE(server.listening()) << server.said << slurp(server.err);
  struct stat st {};
  ASSERT_EQ(lstat((dir / "server.sock").c_str(), &st), 0);
  EXPECT_TRUE(S_ISSOCK(st.st_mode));
  EXPECT_EQ(st.st_mode & 077, 0u) << "mode " << std::oct << (st.st_mode & 0777);
  EXPECT_EQ(st.st_uid, geteuid());
  // ... and the server's own files are made with the umask it was given (restored after the bind).
  const auto in = dir / "hole.msh", out = dir / "out.msh";
  ASSERT_EQ(run_cli("generate hole '" + in.string() + "'").exit_code, 0);
  const CliResult r = run_cli("swap '" + in.string() + "' '" + out.string() + "' --linkage remote --connect unix:" +
                              (dir / "server.sock").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666u) << "mode " << std::oct << (st.st_mode & 0777);
}

/// The local address (hex, as /proc/net/tcp{,6} writes it) of every listening TCP socket on `port`.
std::vector<std::string> listening_on(int port) {
  std::vector<std::string> found;
  char hex_port[8];
  std::snprintf(hex_port, sizeof hex_port, "%04X", port);
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state;
      fields >> slot >> local >> remote >> state;
      const auto colon = local.rfind(':');
      if (state == "0A" && local.substr(colon + 1) == hex_port) found.push_back(local.substr(0, colon));
    }
  }
  return found;
}

int port_of(const std::string& said) {
  std::smatch m;
  if (!std::regex_search(said, m, std::regex(":([0-9]+)\n"))) return -1;
  return std::stoi(m[1]);
}

TEST(Faults, TcpPortListensOnLoopbackOnlyAsTheKernelSeesIt) {
  TempDir dir;
  Server server(dir, "tcp:0");
  ASSERT_TRUE(server.listening()) << server.said << slurp(server.err);
  const int port = port_of(server.said);
  ASSERT_GT(port, 0) << server.said;
  EXPECT_EQ(listening_on(port), std::vector<std::string>{"0100007F"}) << "127.0.0.1 only, in /proc/net/tcp";

  // Every non-loopback IPv4 address of this machine refuses the port.
  ifaddrs* list = nullptr;
  ASSERT_EQ(getifaddrs(&list), 0);
  int tried = 0;
  for (ifaddrs* a = list; a; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    sockaddr_in addr = *reinterpret_cast<sockaddr_in*>(a->ifa_addr);
    if ((ntohl(addr.sin_addr.s_addr) >> 24) == 127) continue;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    char text[INET_ADDRSTRLEN];
    inet_ntop(AF_INET, &addr.sin_addr, text, sizeof text);
    EXPECT_NE(connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0) << "the server answers on " << text;
    close(fd);
    ++tried;
  }
  freeifaddrs(list);
  if (tried == 0) std::cout << "no non-loopback IPv4 address on this machine: only /proc/net/tcp was checked\n";
  RecordProperty("non_loopback_addresses_tried", tried);
}

TEST(Faults, AnExplicitHostIsWhatTheKernelShows) {
  // The control of the test above: the same look in /proc sees an all-interfaces listener.
  TempDir dir;
  Server server(dir, "tcp:0.0.0.0:0");
  ASSERT_TRUE(server.listening()) << server.said << slurp(server.err);
  EXPECT_EQ(listening_on(port_of(server.said)), std::vector<std::string>{"00000000"});
}

}  // namespace
}  // namespace meshswap::testing
