#include "runtime/stream_calls.hpp"

#include "runtime/wait_scope.hpp"
#include "runtime/wire_error.hpp"

namespace meshswap::glue {

void StreamCalls::sent(std::string_view call, kj::Promise<void> promise, kj::WaitScope& own) {
  in_flight_.add(promise.catch_([this, name = std::string(call)](kj::Exception&& exception) {
    if (failure_) return;
    failing_call_ = name;
    failure_.emplace(kj::mv(exception));
  }));
  // A fiber may not poll its own scope, and a call served directly may not turn the loop:
  // there the message goes out at the next wait.
  if (!serving_directly() && &current_wait_scope(own) == &own) own.poll();
}

void StreamCalls::raise_failure() const {
  if (failure_) throw_as_api_error(failing_call_, *failure_);
}

// Unreached: each promise kept catches its own failure.
void StreamCalls::taskFailed(kj::Exception&& exception) {
  if (failure_) return;
  failing_call_ = "a streaming call";
  failure_.emplace(kj::mv(exception));
}

}  // namespace meshswap::glue
