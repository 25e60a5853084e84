#pragma once
// A ProbeStub over a ProbeSkeleton, on one event loop, connected one of two ways:
//
//   local      stub -> local capability -> skeleton -> impl
//   two_party  stub -> capnp RPC client -> in-process pipe -> RPC server -> skeleton -> impl
#include <memory>
#include <string>

#include <capnp/rpc-twoparty.h>
#include <kj/async-io.h>

#include "glue_probe.glue.hpp"

namespace meshswap::probe::testing {

enum class Linkage { local, two_party };

std::string linkage_name(Linkage linkage);

class ProbeConnection {
 public:
  ProbeConnection(Linkage linkage, std::shared_ptr<glue::ProbeApi> impl);
  ~ProbeConnection() noexcept = default;  // kj's handles say noexcept(false); a test's may not

  glue::ProbeStub& stub() { return *stub_; }
  kj::WaitScope& wait() { return io_.waitScope; }

  /// Two-party only: drops the server's end of the connection.
  void close_server() { server_ = nullptr; }

 private:
  kj::AsyncIoContext io_;  // first: outlives everything below
  kj::Own<capnp::TwoPartyServer> server_;
  kj::Own<kj::AsyncIoStream> client_end_;
  kj::Own<capnp::TwoPartyClient> client_;
  std::unique_ptr<glue::ProbeStub> stub_;
};

}  // namespace meshswap::probe::testing
