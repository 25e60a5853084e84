#pragma once
// Which kj::WaitScope a stub waits on.
//
// A stub is built with a WaitScope (the top-level one of its thread). Code running inside a
// skeleton call on a fiber must instead wait on that fiber's WaitScope: the top-level one
// cannot be used from inside an event callback. Invariant, per thread: the active fiber scope
// is set exactly while generated code runs on a serving fiber's stack; it is cleared while that
// fiber is suspended in a wait and when it ends, and restored when the wait returns.
#include <kj/async.h>

namespace meshswap::glue {

/// The fiber's scope while a fiber-served call runs, else `own`.
kj::WaitScope& current_wait_scope(kj::WaitScope& own);

/// True while a skeleton serves a call directly (inside an event callback, on no fiber):
/// nothing may wait there.
bool serving_directly();

/// Marks `scope` as the running fiber's for this object's lifetime.
class FiberScope {
 public:
  explicit FiberScope(kj::WaitScope& scope);
  ~FiberScope();
  FiberScope(const FiberScope&) = delete;
  FiberScope& operator=(const FiberScope&) = delete;
};

/// Marks a direct (fiberless) skeleton call for this object's lifetime.
class DirectCallScope {
 public:
  DirectCallScope();
  ~DirectCallScope();
  DirectCallScope(const DirectCallScope&) = delete;
  DirectCallScope& operator=(const DirectCallScope&) = delete;

 private:
  bool outer_;
};

/// Clears the active fiber scope while this stack is suspended; restores it on return.
class SuspendedFiberScope {
 public:
  SuspendedFiberScope();
  ~SuspendedFiberScope();
  SuspendedFiberScope(const SuspendedFiberScope&) = delete;
  SuspendedFiberScope& operator=(const SuspendedFiberScope&) = delete;

 private:
  kj::WaitScope* suspended_;
};

/// Throws ApiError(not_supported) when called where no wait is possible.
void require_wait_possible();

/// Sends `request` and waits for its response on the scope the calling code may wait on.
/// Refuses (ApiError) before sending when the caller may not wait.
template <class Request>
auto send_and_wait(Request& request, kj::WaitScope& own) {
  require_wait_possible();
  kj::WaitScope& scope = current_wait_scope(own);
  auto response = request.send();
  const SuspendedFiberScope suspended;
  return response.wait(scope);
}

/// Waits for `promise` on the scope the calling code may wait on.
template <class T>
T wait_for(kj::Promise<T>&& promise, kj::WaitScope& own) {
  require_wait_possible();
  kj::WaitScope& scope = current_wait_scope(own);
  const SuspendedFiberScope suspended;
  return promise.wait(scope);
}

}  // namespace meshswap::glue
