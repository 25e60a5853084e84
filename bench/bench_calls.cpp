// Google Benchmark: the cost of one interface call in each linkage (bypass: a virtual call on
// the database's Api; glue: the generated stub and skeleton in one process; remote: the stub
// over a Unix socket to a meshswap-server), on a random-cube mesh of 3,000 points (9,006 tets).
// Per call: getEntAdj (a tet's vertices), getEntArrAdj (64 tets' vertices), getVtxArrCoords
// (64 vertices), createEnt + deleteEnt of a tet. The ratios between linkages are what counts.
#include <benchmark/benchmark.h>

#include <capnp/rpc-twoparty.h>
#include <kj/async-io.h>

#include <filesystem>
#include <memory>

#include "api/db_mesh.hpp"
#include "db/convert.hpp"
#include "gen/random_cube.hpp"
#include "io/mesh_io.hpp"
#include "mesh.glue.hpp"
#include "service.glue.hpp"
#include "spawned_server.hpp"

namespace {

using namespace meshswap;
using idl::EntityTopology;
using idl::EntityType;

enum Way { kBypass = 0, kGlue = 1, kRemote = 2 };

const io::MeshData& cube() {
  static const io::MeshData data = gen::random_cube(3000, 1);
  return data;
}

/// A MeshApi over the cube, reached one way; lives for one benchmark run.
class Connection {
 public:
  explicit Connection(Way way) {
    if (way == kRemote) {
      open_remote();
      return;
    }
    db_ = std::make_shared<api::DbMesh>(std::make_shared<api::MeshInstance>(db::from_mesh_data(cube())));
    if (way == kBypass) {
      mesh_ = db_.get();
      return;
    }
    loop_ = std::make_unique<kj::EventLoop>();
    wait_ = std::make_unique<kj::WaitScope>(*loop_);
    stub_ = std::make_unique<idl::glue::MeshStub>(kj::heap<idl::glue::MeshSkeleton>(db_, wait_.get()), *wait_);
    mesh_ = stub_.get();
  }
  idl::glue::MeshApi& mesh() { return *mesh_; }

 private:
  void open_remote() {
    const auto file = std::filesystem::temp_directory_path() / "meshswap-bench-calls.msh";
    io::write_mesh(cube(), file);
    server_ = std::make_unique<cli::SpawnedServer>(cli::server_beside_this_program());
    io_ = std::make_unique<kj::AsyncIoContext>(kj::setupAsyncIo());
    stream_ = io_->provider->getNetwork().parseAddress(server_->address()).wait(io_->waitScope)->connect().wait(io_->waitScope);
    client_ = std::make_unique<capnp::TwoPartyClient>(*stream_);
    idl::glue::ServiceStub service(client_->bootstrap().castAs<idl::Service>(), io_->waitScope);
    std::shared_ptr<idl::glue::ModelApi> model;
    std::shared_ptr<idl::glue::RelationsApi> relations;
    service.newMesh(3, remote_, model, relations);
    remote_->load(remote_->getRootSet(), file.string(), "");
    std::filesystem::remove(file);
    mesh_ = remote_.get();
  }

  // bypass and glue
  std::shared_ptr<api::DbMesh> db_;
  std::unique_ptr<kj::EventLoop> loop_;
  std::unique_ptr<kj::WaitScope> wait_;
  std::unique_ptr<idl::glue::MeshStub> stub_;
  // remote
  std::unique_ptr<cli::SpawnedServer> server_;
  std::unique_ptr<kj::AsyncIoContext> io_;
  kj::Own<kj::AsyncIoStream> stream_;
  std::unique_ptr<capnp::TwoPartyClient> client_;
  std::shared_ptr<idl::glue::MeshApi> remote_;
  idl::glue::MeshApi* mesh_ = nullptr;
};

std::vector<std::uint64_t> all(idl::glue::MeshApi& mesh, EntityType type) {
  std::vector<std::uint64_t> out;
  mesh.getEntities(mesh.getRootSet(), type, EntityTopology::ALL_TOPOLOGIES, out);
  return out;
}

void BM_GetEntAdj(benchmark::State& state) {
  Connection c(static_cast<Way>(state.range(0)));
  const auto cells = all(c.mesh(), EntityType::REGION);
  std::vector<std::uint64_t> out;
  std::size_t i = 0;
  for (auto _ : state) {
    c.mesh().getEntAdj(cells[i++ % cells.size()], EntityType::VERTEX, out);
    benchmark::DoNotOptimize(out.data());
  }
}

void BM_GetEntArrAdj64(benchmark::State& state) {
  Connection c(static_cast<Way>(state.range(0)));
  const auto cells = all(c.mesh(), EntityType::REGION);
  std::vector<std::uint64_t> out;
  std::vector<std::int32_t> offsets;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t at = (64 * i++) % (cells.size() - 64);
    c.mesh().getEntArrAdj(std::span(cells).subspan(at, 64), EntityType::VERTEX, out, offsets);
    benchmark::DoNotOptimize(out.data());
  }
}

void BM_GetVtxArrCoords64(benchmark::State& state) {
  Connection c(static_cast<Way>(state.range(0)));
  const auto vertices = all(c.mesh(), EntityType::VERTEX);
  std::vector<double> xyz;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t at = (64 * i++) % (vertices.size() - 64);
    c.mesh().getVtxArrCoords(std::span(vertices).subspan(at, 64), idl::StorageOrder::INTERLEAVED, xyz);
    benchmark::DoNotOptimize(xyz.data());
  }
}

// A tet taken out and put back: deleteEnt, then createEnt on the same vertices.
void BM_DeleteThenCreateEnt(benchmark::State& state) {
  Connection c(static_cast<Way>(state.range(0)));
  std::uint64_t cell = all(c.mesh(), EntityType::REGION)[100];
  std::vector<std::uint64_t> vertices;
  c.mesh().getEntAdj(cell, EntityType::VERTEX, vertices);
  idl::CreationStatus status;
  for (auto _ : state) {
    c.mesh().deleteEnt(cell);
    c.mesh().createEnt(EntityTopology::TETRAHEDRON, vertices, cell, status);
  }
}

#define PER_WAY(bm) BENCHMARK(bm)->ArgName("way(0 bypass, 1 glue, 2 remote)")->DenseRange(0, 2)
PER_WAY(BM_GetEntAdj);
PER_WAY(BM_GetEntArrAdj64);
PER_WAY(BM_GetVtxArrCoords64);
PER_WAY(BM_DeleteThenCreateEnt);

}  // namespace

BENCHMARK_MAIN();
