#pragma once
// Capabilities across the glue: an Api object sent as a capnp capability, and a received
// capability seen as an Api. A null shared_ptr travels as an unset capability field, and an
// unset field arrives as a null shared_ptr (the generated code checks has*() first).
#include <memory>
#include <utility>

#include <kj/async.h>
#include <kj/memory.h>

#include "runtime/api_error.hpp"

namespace meshswap::glue {

/// The capability serving `api`. A stub is sent as the capability it already wraps, so that
/// passing a received capability back does not stack a skeleton on a stub.
template <class Skeleton, class Stub, class Api>
typename Skeleton::Serves::Client capability_for(std::shared_ptr<Api> api, kj::WaitScope* wait) {
  if (auto* stub = dynamic_cast<Stub*>(api.get())) return stub->client();
  return kj::heap<Skeleton>(std::move(api), wait);
}

/// The Api of a received capability: a stub that waits on `wait`. A skeleton built without a
/// wait scope cannot call what it receives, so receiving one is an error there.
template <class Stub, class Client>
std::shared_ptr<Stub> stub_for(Client client, kj::WaitScope* wait) {
  if (wait == nullptr) {
    throw ApiError(ErrorCode::not_supported,
                   "received a capability, but the skeleton was built without a wait scope");
  }
  return std::make_shared<Stub>(std::move(client), *wait);
}

}  // namespace meshswap::glue
