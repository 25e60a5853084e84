#include "remote_run.hpp"

#include <capnp/rpc-twoparty.h>
#include <kj/async-io.h>

#include <filesystem>
#include <memory>

#include "service.glue.hpp"
#include "service/address.hpp"
#include "spawned_server.hpp"

namespace meshswap::cli {

namespace {

std::string kj_address_of(const std::string& text) {
  try {
    return service::parse_address(text).kj_address();
  } catch (const service::AddressError& e) {
    throw ServerUnreachable(e.what());
  }
}

SwapRun swap_remotely(idl::glue::ServiceStub& service, const std::string& in, const std::string& out, int dim,
                      const std::string& save_options, const ApiCalls& how, const SwapPlan& plan,
                      const ProgressReport& progress) {
  std::shared_ptr<idl::glue::MeshApi> mesh;
  std::shared_ptr<idl::glue::ModelApi> model;
  std::shared_ptr<idl::glue::RelationsApi> relations;
  service.newMesh(dim, mesh, model, relations);
  const std::uint64_t root = mesh->getRootSet();
  mesh->load(root, std::filesystem::absolute(in).string(), "");
  SwapRun run = run_swaps(views::ApiMesh{*mesh, *model, *relations}, how, plan, progress);
  mesh->save(root, std::filesystem::absolute(out).string(), save_options);
  return run;
}

}  // namespace

SwapRun run_remote(const std::string& in, const std::string& out, const RemoteTarget& target,
                   const ApiCalls& how, const SwapPlan& plan, const ProgressReport& progress) {
  std::unique_ptr<SpawnedServer> spawned;
  if (target.spawn) spawned = std::make_unique<SpawnedServer>(server_beside_this_program(), target.db);
  const std::string address = kj_address_of(spawned ? spawned->address() : target.connect.value_or(""));
  auto io = kj::setupAsyncIo();
  kj::Own<kj::AsyncIoStream> stream;
  try {
    stream = io.provider->getNetwork().parseAddress(address).wait(io.waitScope)->connect().wait(io.waitScope);
  } catch (const kj::Exception& e) {
    throw ServerUnreachable("cannot reach the mesh server at " + address + ": " + e.getDescription().cStr());
  }
  capnp::TwoPartyClient client(*stream);
  idl::glue::ServiceStub service(client.bootstrap().castAs<idl::Service>(), io.waitScope);
  return swap_remotely(service, in, out, target.dim, target.save_options, how, plan, progress);
}

}  // namespace meshswap::cli
