// glue_client ADDRESS FILE: asks the meshswap-server at ADDRESS (unix:PATH) for a new 3D mesh,
// has it load FILE, and prints its vertex and tetrahedron counts, through the generated stubs.
#include <capnp/rpc-twoparty.h>
#include <kj/async-io.h>

#include <iostream>
#include <memory>
#include <string>

#include "mesh.glue.hpp"
#include "service.glue.hpp"

int main(int argc, char** argv) {
  if (argc != 3) return std::cerr << "usage: glue_client unix:PATH FILE\n", 2;
  auto io = kj::setupAsyncIo();
  auto stream = io.provider->getNetwork().parseAddress(argv[1]).wait(io.waitScope)->connect().wait(io.waitScope);
  capnp::TwoPartyClient client(*stream);
  meshswap::idl::glue::ServiceStub service(client.bootstrap().castAs<meshswap::idl::Service>(), io.waitScope);
  std::shared_ptr<meshswap::idl::glue::MeshApi> mesh;
  std::shared_ptr<meshswap::idl::glue::ModelApi> model;
  std::shared_ptr<meshswap::idl::glue::RelationsApi> relations;
  service.newMesh(3, mesh, model, relations);
  const auto root = mesh->getRootSet();
  mesh->load(root, argv[2], "");
  std::cout << "vertices " << mesh->getNumOfType(root, meshswap::idl::EntityType::VERTEX) << " tetrahedra "
            << mesh->getNumOfType(root, meshswap::idl::EntityType::REGION) << "\n";
  return 0;
}
