#include "probe_connection.hpp"

namespace meshswap::probe::testing {

std::string linkage_name(Linkage linkage) {
  return linkage == Linkage::local ? "local" : "two_party";
}

ProbeConnection::ProbeConnection(Linkage linkage, std::shared_ptr<glue::ProbeApi> impl)
    : io_(kj::setupAsyncIo()) {
  Probe::Client served = kj::heap<glue::ProbeSkeleton>(std::move(impl), &io_.waitScope);
  if (linkage == Linkage::local) {
    stub_ = std::make_unique<glue::ProbeStub>(served, io_.waitScope);
    return;
  }
  auto pipe = io_.provider->newTwoWayPipe();
  server_ = kj::heap<capnp::TwoPartyServer>(served);
  server_->accept(kj::mv(pipe.ends[0]));
  client_end_ = kj::mv(pipe.ends[1]);
  client_ = kj::heap<capnp::TwoPartyClient>(*client_end_);
  stub_ = std::make_unique<glue::ProbeStub>(client_->bootstrap().castAs<Probe>(), io_.waitScope);
}

}  // namespace meshswap::probe::testing
