// The remote linkage under stress: real server and client processes, killed mid-run; bad
// calls over RPC; a user quality measure served by another process.
#include <capnp/ez-rpc.h>

#include <cmath>
#include <fstream>
#include <poll.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "db/convert.hpp"
#include "io/mesh_io.hpp"
#include "runtime/api_error.hpp"
#include "server_process.hpp"
#include "service.glue.hpp"
#include "service/api_qual_measure.hpp"
#include "swap.glue.hpp"
#include "swap_run.hpp"

namespace meshswap::testing {
namespace {

using namespace std::chrono_literals;

/// A random cube big enough that a remote swap in the paper's call pattern lasts seconds.
std::filesystem::path slow_mesh(const TempDir& dir) {
  const auto file = dir / "cube.msh";
  const CliResult g = run_cli("generate random-cube '" + file.string() + "' --points 3000 --seed 3");
  EXPECT_EQ(g.exit_code, 0) << g.err;
  return file;
}

std::vector<std::string> remote_swap(const std::filesystem::path& in, const std::filesystem::path& out,
                                     const ServerProcess& server, const char* pattern) {
  return {MESHSWAP_BINARY, "swap", in.string(), out.string(), "--criterion", "delaunay,max-min-sine",
          "--linkage", "remote", "--call-pattern", pattern, "--connect", server.address()};
}

TEST(Remote, ServerSurvivesAClientKilledMidSwapAndServesTheNext) {
  TempDir dir;
  const auto in = slow_mesh(dir);
  const auto small = dir / "small.msh", native = dir / "native.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + small.string() + "' --points 300 --seed 5").exit_code, 0);
  ASSERT_EQ(run_cli("swap '" + small.string() + "' '" + native.string() + "' --criterion delaunay,max-min-sine").exit_code, 0);
  ServerProcess server(dir);
  ASSERT_TRUE(server.listening());
  {
    Child doomed(remote_swap(in, dir / "doomed.msh", server, "single"), dir / "c.out", dir / "c.err");
    std::this_thread::sleep_for(1500ms);
    ASSERT_TRUE(doomed.running()) << "the swap ended too soon to be killed in the middle";
    doomed.signal(SIGKILL);
    EXPECT_EQ(doomed.wait(), 128 + SIGKILL);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "doomed.msh"));
  const auto next = dir / "next.msh";
  const CliResult r = run_cli("swap '" + small.string() + "' '" + next.string() +
                              "' --criterion delaunay,max-min-sine --linkage remote --connect " + server.address());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(slurp(next) == slurp(native));
  EXPECT_TRUE(server.child().running());
}

// In the block pattern the client is then sending unanswered batches (a cavity stream): the
// death comes out at its next call. Its mesh is larger, since that pattern is much faster.
TEST(Remote, ClientExitsWithCode4WhenTheServerDies) {
  for (const char* pattern : {"single", "block"}) {
    SCOPED_TRACE(pattern);
    TempDir dir;
    std::filesystem::path in = slow_mesh(dir);
    if (std::string(pattern) == "block") {
      in = dir / "large.msh";
      ASSERT_EQ(run_cli("generate random-cube '" + in.string() + "' --points 30000 --seed 3").exit_code, 0);
    }
    ServerProcess server(dir);
    ASSERT_TRUE(server.listening());
    Child client(remote_swap(in, dir / "out.msh", server, pattern), dir / "c.out", dir / "c.err");
    std::this_thread::sleep_for(1500ms);
    ASSERT_TRUE(client.running());
    server.child().signal(SIGKILL);
    EXPECT_EQ(client.wait(), 4);
    EXPECT_NE(slurp(dir / "c.err").find("server"), std::string::npos) << slurp(dir / "c.err");
    EXPECT_FALSE(std::filesystem::exists(dir / "out.msh"));
  }
}

TEST(Remote, TwoClientsAtOnce) {
  TempDir dir;
  ServerProcess server(dir);
  ASSERT_TRUE(server.listening());
  std::vector<std::unique_ptr<Child>> clients;
  for (int k = 0; k < 2; ++k) {
    const auto in = dir / ("cube" + std::to_string(k) + ".msh");
    ASSERT_EQ(run_cli("generate random-cube '" + in.string() + "' --points 200 --seed " + std::to_string(k)).exit_code, 0);
    ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + (dir / ("native" + std::to_string(k) + ".msh")).string() +
                      "' --criterion delaunay,max-min-sine").exit_code, 0);
    clients.push_back(std::make_unique<Child>(remote_swap(in, dir / ("remote" + std::to_string(k) + ".msh"), server, "block"),
                                              dir / ("c" + std::to_string(k) + ".out"), dir / ("c" + std::to_string(k) + ".err")));
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(clients[static_cast<std::size_t>(k)]->wait(), 0) << slurp(dir / ("c" + std::to_string(k) + ".err"));
    EXPECT_TRUE(slurp(dir / ("remote" + std::to_string(k) + ".msh")) == slurp(dir / ("native" + std::to_string(k) + ".msh")));
  }
}

/// Runs meshswap-server with these arguments to its end; its exit code, stderr in *err.
int run_server(const std::string& args, const TempDir& dir, std::string* err) {
  const auto file = dir / "run-server.err";
  // `timeout`: a server that wrongly starts serving must not hang the test.
  const int status = std::system(("timeout 20 '" + std::string(MESHSWAP_SERVER_BINARY) + "' " + args + " >/dev/null 2>'" +
                                  file.string() + "'").c_str());
  *err = slurp(file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Remote, AStaleSocketFileIsReplacedALiveOneIsNot) {
  TempDir dir;
  {
    ServerProcess first(dir);
    ASSERT_TRUE(first.listening());
    first.child().signal(SIGKILL);  // dies without removing its socket file
    first.child().wait();
  }
  ASSERT_TRUE(std::filesystem::exists(dir / "server.sock"));
  ServerProcess second(dir);
  ASSERT_TRUE(second.listening()) << second.errors();
  const auto perms = std::filesystem::status(second.socket()).permissions();
  EXPECT_EQ(perms & (std::filesystem::perms::group_all | std::filesystem::perms::others_all),
            std::filesystem::perms::none);  // owner only
  std::string err;
  EXPECT_EQ(run_server("--listen unix:" + second.socket(), dir, &err), 3);
  EXPECT_NE(err.find("another server is listening"), std::string::npos) << err;
  EXPECT_TRUE(second.child().running());
  const auto plain = dir / "not-a-socket";
  std::ofstream(plain) << "data";
  EXPECT_EQ(run_server("--listen unix:" + plain.string(), dir, &err), 3);
  EXPECT_NE(err.find("not a socket"), std::string::npos) << err;
  EXPECT_EQ(slurp(plain), "data");
}

TEST(Remote, TcpListensOnLoopbackUnlessToldOtherwise) {
  TempDir dir;
  Child server({MESHSWAP_SERVER_BINARY, "--listen", "tcp:0"}, dir / "tcp.out", dir / "tcp.err");
  std::string said;
  for (int i = 0; i < 300 && (said = slurp(dir / "tcp.out")).find('\n') == std::string::npos; ++i) {
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(said.rfind("listening on tcp:127.0.0.1:", 0), 0u) << said << slurp(dir / "tcp.err");
  std::string err;
  EXPECT_EQ(run_server("--listen tcp:99999", dir, &err), 3);
  EXPECT_NE(err.find("not a port"), std::string::npos) << err;
}

/// The iBase code of the ApiError `call` raises; -1 for none, -2 for a lost connection.
template <typename Call>
int error_code_of(Call call) {
  try {
    call();
  } catch (const glue::ApiError& e) {
    return e.code();
  } catch (const glue::PeerGone&) {
    return -2;
  }
  return -1;
}

/// A client of `server` holding a mesh of its own, loaded from `file`.
struct RemoteMesh {
  RemoteMesh(const ServerProcess& server, const std::filesystem::path& file)
      : client("unix:" + server.socket()), service(client.getMain<idl::Service>(), client.getWaitScope()) {
    service.newMesh(3, mesh, model, relations);
    mesh->load(mesh->getRootSet(), file.string(), "");
  }
  capnp::EzRpcClient client;
  idl::glue::ServiceStub service;
  std::shared_ptr<idl::glue::MeshApi> mesh;
  std::shared_ptr<idl::glue::ModelApi> model;
  std::shared_ptr<idl::glue::RelationsApi> relations;
};

/// Swaps the server's shared mesh in a child process, through stubs in `pattern`.
std::unique_ptr<Child> shared_mesh_swapper(const ServerProcess& server, views::CallPattern pattern) {
  const pid_t pid = fork();
  if (pid == 0) {
    capnp::EzRpcClient client("unix:" + server.socket());
    idl::glue::ServiceStub service(client.getMain<idl::Service>(), client.getWaitScope());
    std::shared_ptr<idl::glue::MeshApi> mesh;
    std::shared_ptr<idl::glue::ModelApi> model;
    std::shared_ptr<idl::glue::RelationsApi> relations;
    service.sharedMesh(mesh, model, relations);
    cli::SwapPlan plan;
    plan.criteria = {swap::Criterion::delaunay, swap::Criterion::max_min_sine};
    cli::run_swaps(views::ApiMesh{*mesh, *model, *relations}, cli::ApiCalls{pattern, false}, plan);
    _exit(0);
  }
  return std::make_unique<Child>(pid);
}

/// The volume of a tet mesh, summed here from its coordinates.
double volume_of(const io::MeshData& m) {
  double sum = 0;
  for (std::size_t c = 0; c < m.cell_count(); ++c) {
    const auto p = [&](int i, int k) { return m.xyz[3 * m.cells[4 * c + static_cast<std::size_t>(i)] + static_cast<std::size_t>(k)]; };
    double a[3][3];
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) a[i][k] = p(i + 1, k) - p(0, k);
    }
    sum += (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
            a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])) / 6;
  }
  return sum;
}

struct SharedMesh {
  explicit SharedMesh(const ServerProcess& server)
      : client("unix:" + server.socket()), service(client.getMain<idl::Service>(), client.getWaitScope()) {
    service.sharedMesh(mesh, model, relations);
  }
  std::int32_t cells() { return mesh->getNumOfType(mesh->getRootSet(), idl::EntityType::REGION); }
  capnp::EzRpcClient client;
  idl::glue::ServiceStub service;
  std::shared_ptr<idl::glue::MeshApi> mesh;
  std::shared_ptr<idl::glue::ModelApi> model;
  std::shared_ptr<idl::glue::RelationsApi> relations;
};

// Whole or not at all: every swap reaches the database as one cavity, checked whole, so a
// client killed at any moment leaves the shared mesh valid — changed, but never half-swapped.
TEST(Remote, AClientKilledMidSwapLeavesTheSharedMeshValid) {
  TempDir dir;
  const auto in = dir / "cube.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + in.string() + "' --points 20000 --seed 4").exit_code, 0);
  const io::MeshData original = io::read_mesh(in);
  for (views::CallPattern pattern : {views::CallPattern::single, views::CallPattern::block}) {
    SCOPED_TRACE(pattern == views::CallPattern::single ? "single" : "block");
    ServerProcess server(dir, {"--mesh", in.string()});
    ASSERT_TRUE(server.listening()) << server.errors();
    const auto before = static_cast<std::int32_t>(original.cell_count());
    {
      // Forked before this process makes an event loop of its own (one per thread).
      const auto doomed = shared_mesh_swapper(server, pattern);
      SharedMesh watcher(server);
      // Killed once the shared mesh has changed (some swaps are in), while it still swaps.
      for (int i = 0; i < 1200 && watcher.cells() == before; ++i) std::this_thread::sleep_for(50ms);
      ASSERT_NE(watcher.cells(), before) << "no swap reached the server within a minute";
      ASSERT_TRUE(doomed->running()) << "the swap ended too soon to be killed in the middle";
      doomed->signal(SIGKILL);
      EXPECT_EQ(doomed->wait(), 128 + SIGKILL);
    }
    SharedMesh after_kill(server);
    const auto saved = dir / "after-kill.msh";
    after_kill.mesh->save(after_kill.mesh->getRootSet(), saved.string(), "");
    // read_mesh refuses inverted, flat, duplicate or non-manifold cells and open boundaries.
    const io::MeshData after = io::read_mesh(saved);
    EXPECT_TRUE(db::from_mesh_data(after).is_valid());
    EXPECT_EQ(after.vertex_count(), original.vertex_count());
    EXPECT_NE(after.cells, original.cells);
    EXPECT_NEAR(volume_of(after), volume_of(original), 1e-9 * volume_of(original));
  }
}

TEST(Remote, BadCallsGetErrorsAndTheServerKeepsServing) {
  TempDir dir;
  const auto in = dir / "cube.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + in.string() + "' --points 100").exit_code, 0);
  ServerProcess server(dir);
  ASSERT_TRUE(server.listening());
  RemoteMesh remote(server, in);
  const std::shared_ptr<idl::glue::MeshApi>& mesh = remote.mesh;
  const std::uint64_t root = mesh->getRootSet();
  std::vector<std::uint64_t> cells, out;
  mesh->getEntities(root, idl::EntityType::REGION, idl::EntityTopology::ALL_TOPOLOGIES, cells);
  ASSERT_FALSE(cells.empty());
  double x, y, z;
  EXPECT_EQ(error_code_of([&] { mesh->getEntAdj(0x123456789abcull, idl::EntityType::VERTEX, out); }), 7);  // forged
  EXPECT_EQ(error_code_of([&] { mesh->getVtxCoord(cells[0], x, y, z); }), 9);  // wrong type
  EXPECT_EQ(error_code_of([&] { mesh->getNumOfType(cells[0], idl::EntityType::VERTEX); }), 17);  // not a set
  mesh->deleteEnt(cells[0]);
  EXPECT_EQ(error_code_of([&] { mesh->getEntAdj(cells[0], idl::EntityType::VERTEX, out); }), 7);  // stale
  EXPECT_EQ(error_code_of([&] { mesh->load(root, (dir / "missing.msh").string(), ""); }), 1);  // not empty
  // A message over the receiver's limit (64 MiB) is refused; this connection may close.
  const std::vector<std::uint64_t> huge(std::size_t{10} << 20, cells[1]);
  std::vector<double> coords;
  EXPECT_NE(error_code_of([&] { mesh->getVtxArrCoords(huge, idl::StorageOrder::BLOCKED, coords); }), -1);
  // ... and the server serves the next client.
  capnp::EzRpcClient next("unix:" + server.socket());
  idl::glue::ServiceStub service2(next.getMain<idl::Service>(), next.getWaitScope());
  std::shared_ptr<idl::glue::MeshApi> mesh2;
  std::shared_ptr<idl::glue::ModelApi> model2;
  std::shared_ptr<idl::glue::RelationsApi> relations2;
  service2.newMesh(3, mesh2, model2, relations2);
  EXPECT_NE(mesh2->getRootSet(), 0u);
  EXPECT_TRUE(server.child().running());
}

TEST(Remote, TheServersSwapServiceSwapsAMeshTheServerHolds) {
  TempDir dir;
  const auto in = dir / "cube.msh", native = dir / "native.msh", out = dir / "served.msh";
  ASSERT_EQ(run_cli("generate random-cube '" + in.string() + "' --points 300 --seed 9").exit_code, 0);
  ASSERT_EQ(run_cli("swap '" + in.string() + "' '" + native.string() + "' --criterion delaunay,max-min-sine").exit_code, 0);
  ServerProcess server(dir);
  ASSERT_TRUE(server.listening());
  RemoteMesh remote(server, in);
  idl::glue::ServiceStub& service = remote.service;
  const std::shared_ptr<idl::glue::MeshApi>& mesh = remote.mesh;
  const std::uint64_t root = mesh->getRootSet();
  const std::shared_ptr<idl::glue::Swap3DApi> swap = service.newSwap3D();
  swap->setMeshData(mesh);
  swap->setModelData(remote.model);
  swap->setAssocData(remote.relations);
  EXPECT_TRUE(swap->isEdgeSwappingAllowed());
  EXPECT_FALSE(swap->isBdryMutable());
  swap->setSwapType(idl::SwapType::DELAUNAY);
  const int delaunay = swap->swapAll(root, 0);
  swap->setSwapType(idl::SwapType::MAX_MIN_SINE);
  EXPECT_EQ(swap->getSwapType(), idl::SwapType::MAX_MIN_SINE);
  const int sine = swap->swapAll(root, 0);
  EXPECT_GT(delaunay, 0);
  EXPECT_GT(sine, 0);
  mesh->save(root, out.string(), "");
  EXPECT_TRUE(slurp(out) == slurp(native));
  EXPECT_EQ(error_code_of([&] { swap->swapAll(0x42, 0); }), 17);  // not a set
}

// ---- a user quality measure in another process --------------------------------------------

/// The smallest angle's sine of a triangle given as 3 points (x, y, z each).
double smallest_sine(std::span<const double> c) {
  double worst = 1;
  for (int i = 0; i < 3; ++i) {
    const double* a = &c[static_cast<std::size_t>(3 * i)];
    const double* b = &c[static_cast<std::size_t>(3 * ((i + 1) % 3))];
    const double* d = &c[static_cast<std::size_t>(3 * ((i + 2) % 3))];
    const double u[2] = {b[0] - a[0], b[1] - a[1]}, v[2] = {d[0] - a[0], d[1] - a[1]};
    const double cross = std::abs(u[0] * v[1] - u[1] * v[0]);
    worst = std::min(worst, cross / (std::hypot(u[0], u[1]) * std::hypot(v[0], v[1])));
  }
  return worst;
}

/// Worsening on purpose (the smaller the smallest sine, the "better"): nothing built in does that.
class WorseningMeasure final : public idl::glue::QualMeasureApi {
 public:
  bool shouldMinimize() override { return true; }
  double calcQuality(std::span<const double> coords) override { return smallest_sine(coords); }
};

class LocalWorsening final : public swap::QualMeasure {
 public:
  double calc_quality(std::span<const std::array<double, 3>> cell) const override {
    return smallest_sine(std::span(cell.data()->data(), 3 * cell.size()));
  }
  bool should_minimize() const override { return true; }
};

/// Serves WorseningMeasure on `socket` in a child process until killed. Returns once the
/// child listens: the child writes a byte to a pipe when its port is bound and listening (the
/// socket file appears at bind, before listen, so a client that only waited for the file
/// could be refused).
std::unique_ptr<Child> measure_process(const std::string& socket) {
  int ready[2];
  if (pipe(ready) != 0) ADD_FAILURE() << "pipe failed";
  const pid_t pid = fork();
  if (pid == 0) {
    close(ready[0]);
    capnp::EzRpcServer server(kj::heap<idl::glue::QualMeasureSkeleton>(std::make_shared<WorseningMeasure>()),
                              "unix:" + socket);
    server.getPort().wait(server.getWaitScope());
    const char byte = 1;
    if (write(ready[1], &byte, 1) != 1) _exit(1);
    kj::NEVER_DONE.wait(server.getWaitScope());
    _exit(0);
  }
  close(ready[1]);
  pollfd wait_for{ready[0], POLLIN, 0};
  char byte = 0;
  EXPECT_TRUE(poll(&wait_for, 1, 20000) == 1 && read(ready[0], &byte, 1) == 1) << "the measure's server did not listen";
  close(ready[0]);
  return std::make_unique<Child>(pid);
}

db::MeshDb hole_mesh(const TempDir& dir) {
  const auto file = dir / "hole.msh";
  EXPECT_EQ(run_cli("generate hole '" + file.string() + "' --good").exit_code, 0);
  return db::from_mesh_data(io::read_mesh(file));
}

TEST(Remote, AUserQualMeasureInAnotherProcessIsCalledBackAndObeyed) {
  TempDir dir;
  const std::string socket = (dir / "measure.sock").string();
  const auto server = measure_process(socket);
  capnp::EzRpcClient client("unix:" + socket);
  service::ApiQualMeasure remote(
      std::make_shared<idl::glue::QualMeasureStub>(client.getMain<idl::QualMeasure>(), client.getWaitScope()));
  const LocalWorsening local;
  EXPECT_TRUE(remote.should_minimize());

  db::MeshDb by_remote = hole_mesh(dir), by_local = hole_mesh(dir);
  cli::SwapPlan plan;
  plan.criteria = {swap::Criterion::user};
  plan.user = &remote;
  const cli::SwapRun r = cli::run_swaps(by_remote, plan);
  plan.user = &local;
  const cli::SwapRun l = cli::run_swaps(by_local, plan);
  EXPECT_GT(r.swaps(), 100u);  // it did swap, the way the measure asks
  EXPECT_EQ(r.swaps(), l.swaps());
  const io::MeshData a = db::to_mesh_data(by_remote), b = db::to_mesh_data(by_local);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.xyz, b.xyz);
}

}  // namespace
}  // namespace meshswap::testing
