// meshswap-server --listen unix:PATH | tcp:[HOST:]PORT [--mesh FILE] [--db ours|cgal]
//
// Serves meshswap's mesh database (or CGAL's, --db cgal) over Cap'n Proto RPC: each client gets the Service
// interface (idl/service.capnp), makes meshes of its own (freed when it goes) or shares the
// one given by --mesh, and runs the swap itself or asks the server's Swap service to.
// Several clients at once; one client's failure or death never stops the others.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <capnp/rpc-twoparty.h>
#include <kj/async-io.h>
#include <kj/async-unix.h>

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "api/mesh_instance.hpp"
#include "api/mesh_file.hpp"
#include "cgal/cgal_idl.hpp"
#include "db/error.hpp"
#include "io/gmsh_session.hpp"
#include "service/address.hpp"
#include "service/mesh_service.hpp"
#include "support/huge_page_heap.hpp"

namespace {

constexpr const char* kHelp = R"(usage: meshswap-server --listen ADDRESS [--mesh FILE] [--db ours|cgal]

Serves meshes over Cap'n Proto RPC (idl/service.capnp) until SIGTERM or SIGINT.
  --listen unix:PATH       a Unix socket, created owner-only (a stale socket file is replaced)
  --listen tcp:PORT        TCP on 127.0.0.1 (loopback only); PORT 0 picks a free port
  --listen tcp:HOST:PORT   TCP on HOST: an explicit choice (0.0.0.0 listens on every interface)
  --mesh FILE              a mesh every client can open (Service.sharedMesh; --db ours only)
  --db ours|cgal           the database of the meshes clients make (Service.newMesh): meshswap's
                           own (the default) or CGAL's (a Mesh_complex_3_in_triangulation_3 in
                           3D, a Constrained_triangulation_2 in 2D; what it offers of the Mesh
                           interface: the README, "CGAL, the worked example")
There is no authentication: anyone who can reach the address can read, change and save
meshes, and make the server read and write files as its own user. Prefer a Unix socket.
Prints "listening on ADDRESS" on stdout once it accepts connections.
exit codes: 0 stopped by a signal, 2 usage, 3 bad input (address or mesh file)
)";

struct Options {
  std::string listen;
  std::optional<std::string> mesh;
  std::string db = "ours";
};

std::optional<Options> parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::cout << kHelp;
      std::exit(0);
    }
    if ((a == "--listen" || a == "--mesh" || a == "--db") && i + 1 < argc) {
      (a == "--listen" ? o.listen : a == "--db" ? o.db : o.mesh.emplace()) = argv[++i];
      continue;
    }
    std::cerr << "meshswap-server: unexpected argument '" << a << "' (see --help)\n";
    return std::nullopt;
  }
  if (o.listen.empty()) {
    std::cerr << "meshswap-server: --listen ADDRESS is required (see --help)\n";
    return std::nullopt;
  }
  if (o.db != "ours" && o.db != "cgal") {
    std::cerr << "meshswap-server: unknown database '" << o.db << "' (ours, cgal)\n";
    return std::nullopt;
  }
  if (o.db == "cgal" && o.mesh) {
    std::cerr << "meshswap-server: --mesh serves meshswap's own database (not with --db cgal)\n";
    return std::nullopt;
  }
  return o;
}

/// newMesh on CGAL's database.
meshswap::service::NewMesh new_mesh_on(const std::string& db) {
  using namespace meshswap;
  if (db != "cgal") return {};
  return [](std::int32_t dim) -> api::MeshInterfaces { return cgal::new_cgal_idl(dim); };
}

std::shared_ptr<meshswap::api::MeshInstance> load_shared(const std::optional<std::string>& file) {
  if (!file) return nullptr;
  auto instance = std::make_shared<meshswap::api::MeshInstance>(meshswap::api::read_database(*file));
  instance->batches_on_callers_thread();  // the server's loop runs beside its clients already
  return instance;
}

int serve(const Options& options) {
  using namespace meshswap;
  // gmsh stays initialized while the server runs. Each client's file is read in a session of
  // its own, and a session that initialized gmsh and finalized it again would cost the server
  // ~7 KiB a client for good (gmsh's own start leaks, and glibc's setenv keeps every string
  // gmsh sets). The sessions nested in this one clear gmsh's models as they end. Without
  // gmsh (its plugin missing) the server serves what needs none and refuses the rest.
  std::optional<io::GmshSession> gmsh_while_serving;
  try {
    gmsh_while_serving.emplace();
  } catch (const io::GmshUnavailable& e) {
    std::cerr << "meshswap-server: " << e.what() << "; files that gmsh would read are refused" << std::endl;
  }
  const service::Address address = service::parse_address(options.listen);
  auto shared = load_shared(options.mesh);
  if (address.kind == service::Address::Kind::unix_socket) service::clear_stale_socket(address.path);

  kj::UnixEventPort::captureSignal(SIGTERM);
  kj::UnixEventPort::captureSignal(SIGINT);
  auto io = kj::setupAsyncIo();
  const mode_t old_mask = umask(0077);  // the socket file: owner only
  auto listener = io.provider->getNetwork().parseAddress(address.kj_address()).wait(io.waitScope)->listen();
  umask(old_mask);

  capnp::TwoPartyServer server(
      kj::heap<idl::glue::ServiceSkeleton>(std::make_shared<service::MeshService>(shared, new_mesh_on(options.db)), &io.waitScope));
  auto serving = server.listen(*listener);
  service::Address actual = address;
  if (address.kind == service::Address::Kind::tcp) actual.port = static_cast<int>(listener->getPort());
  std::cout << "listening on " << actual.text() << std::endl;

  auto stop = io.unixEventPort.onSignal(SIGTERM).exclusiveJoin(io.unixEventPort.onSignal(SIGINT));
  stop.exclusiveJoin(serving.then([] { return siginfo_t{}; })).wait(io.waitScope);
  if (address.kind == service::Address::Kind::unix_socket) unlink(address.path.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  meshswap::swap::use_huge_page_heap();  // a server builds and changes meshes too
  const auto options = parse(argc, argv);
  if (!options) return 2;
  try {
    return serve(*options);
  } catch (const meshswap::service::AddressError& e) {
    std::cerr << "meshswap-server: " << e.what() << "\n";
    return 3;
  } catch (const meshswap::io::MeshFileError& e) {
    std::cerr << "meshswap-server: " << e.what() << "\n";
    return 3;
  } catch (const kj::Exception& e) {
    std::cerr << "meshswap-server: " << e.getDescription().cStr() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "meshswap-server: " << e.what() << "\n";
    return 1;
  }
}
