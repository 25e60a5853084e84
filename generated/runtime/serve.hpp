#pragma once
// How a skeleton runs one call of its (synchronous) Api implementation inside a capnp server
// method, and how the implementation's errors become what the caller's stub decodes:
//   ApiError           -> FAILED kj::Exception carrying code and message (see wire_error.hpp)
//   other std::exception -> the same, with code failure (24) and its what()
//   kj::Exception      -> passes unchanged
//
// Two ways to run:
//  - serve_now: on the event loop's stack, to completion, before the next call starts. Fast;
//    the implementation may not wait, so it may not call through a stub.
//  - serve_in_fiber: on a fiber from a shared pool. The implementation may call through stubs
//    (they wait on the fiber's WaitScope); other calls may run while it waits.
#include <cstddef>
#include <exception>
#include <utility>

#include <kj/async.h>

#include "runtime/api_error.hpp"
#include "runtime/wait_scope.hpp"
#include "runtime/wire_error.hpp"

namespace meshswap::glue {

/// Stack size of a serving fiber: an implementation may run a whole algorithm there.
inline constexpr std::size_t kServingFiberStack = std::size_t{8} << 20;

const kj::FiberPool& serving_fibers();

/// Runs `body`; returns the exception its caller must see, if any.
template <class Body>
kj::Maybe<kj::Exception> run_translating(Body& body) {
  try {
    body();
    return nullptr;
  } catch (const ApiError& error) {
    return encode_api_error(error.code(), error.what());
  } catch (const kj::Exception&) {
    throw;
  } catch (const std::exception& error) {
    return encode_api_error(static_cast<int>(ErrorCode::failure), error.what());
  }
}

template <class Body>
kj::Promise<void> serve_now(Body&& body) {
  const DirectCallScope direct;
  KJ_IF_MAYBE(exception, run_translating(body)) {
    return kj::mv(*exception);
  }
  return kj::READY_NOW;
}

template <class Body>
kj::Promise<void> serve_in_fiber(Body&& body) {
  return serving_fibers().startFiber(
      [body = std::forward<Body>(body)](kj::WaitScope& scope) mutable {
        const FiberScope active(scope);
        KJ_IF_MAYBE(exception, run_translating(body)) {
          kj::throwFatalException(kj::mv(*exception));
        }
      });
}

}  // namespace meshswap::glue
