#pragma once
// Capabilities across the glue: an Api object sent as a capnp capability, and a received
// capability seen as an Api. A null shared_ptr travels as an unset capability field, and an
// unset field arrives as a null shared_ptr (the generated code checks has*() first).
//
// Every skeleton the glue makes for an Api it sends is registered in its interface's
// process-wide server set, so that a capability coming back to the process that serves it
// (say, a Mesh a server handed out, passed back to that server's Swap service) arrives as the
// Api itself — no stub, no loopback calls — and a server can tell its own objects.
#include <capnp/capability.h>

#include <memory>
#include <type_traits>
#include <utility>

#include <kj/async.h>
#include <kj/memory.h>

#include "runtime/api_error.hpp"
#include "runtime/wait_scope.hpp"

namespace meshswap::glue {

/// The skeletons of interface T this process made for Apis it sent (never destroyed: the
/// capabilities may outlive any owner).
template <class T>
capnp::CapabilityServerSet<T>& local_servers() {
  static auto* servers = new capnp::CapabilityServerSet<T>();
  return *servers;
}

/// The capability serving `api`. A stub is sent as the capability it already wraps, so that
/// passing a received capability back does not stack a skeleton on a stub.
template <class Skeleton, class Stub, class Api>
typename Skeleton::Serves::Client capability_for(std::shared_ptr<Api> api, kj::WaitScope* wait) {
  if (auto* stub = dynamic_cast<Stub*>(api.get())) return stub->client();
  return local_servers<typename Skeleton::Serves>().add(kj::heap<Skeleton>(std::move(api), wait));
}

/// The Api of a received capability: the implementation itself when one of this process's
/// skeletons serves it, otherwise a stub that waits on `wait`. A skeleton built without a
/// wait scope cannot call what it receives, so receiving one is an error there.
template <class Skeleton, class Stub, class Client>
std::remove_cvref_t<decltype(std::declval<Skeleton&>().impl())> api_for(Client client, kj::WaitScope* wait) {
  if (wait == nullptr) {
    throw ApiError(ErrorCode::not_supported,
                   "received a capability, but the skeleton was built without a wait scope");
  }
  auto local = wait_for(local_servers<typename Skeleton::Serves>().getLocalServer(client), *wait);
  KJ_IF_MAYBE(server, local) {
    return static_cast<Skeleton&>(*server).impl();
  }
  return std::make_shared<Stub>(std::move(client), *wait);
}

}  // namespace meshswap::glue
