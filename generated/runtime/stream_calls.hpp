#pragma once
// The streaming calls (`-> stream`) a stub has sent and not yet seen answered.
//
// A streaming call is sent without waiting for its answer, so that the caller can go on while
// the callee works. Its failure cannot be raised where it was made: it is kept, and raised by
// the stub's next call of any method (`raise_failure`), naming the streaming call that failed.
// Invariant: `failure_` holds the first failure seen among the calls sent, and stays once set
// (a stream that failed has lost what came after, so every later call fails too).
//
// A callee that can fail a streaming call should also let a later ordinary call report it:
// capnp delivers the calls on one capability in order, but a streaming call's own promise
// only says when to send more, and its failure may reach this side after the next call's
// answer.
#include <optional>
#include <string>
#include <string_view>

#include <kj/async.h>

namespace meshswap::glue {

class StreamCalls final : private kj::TaskSet::ErrorHandler {
 public:
  StreamCalls() : in_flight_(*this) {}

  /// Keeps the promise of a streaming call sent (a failure is kept), then lets the event loop
  /// run without blocking, where that is allowed, so that the message goes out now.
  void sent(std::string_view call, kj::Promise<void> promise, kj::WaitScope& own);
  /// Throws (as ApiError or PeerGone, naming the call that failed) the failure kept, if any.
  void raise_failure() const;

 private:
  void taskFailed(kj::Exception&& exception) override;

  kj::TaskSet in_flight_;
  std::string failing_call_;  // the call of the promise failure_ came from
  std::optional<kj::Exception> failure_;
};

}  // namespace meshswap::glue
