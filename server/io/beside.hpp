#pragma once
// Beside: a job run on a second thread from construction, while the caller goes on (internal
// to io/: the read's measure beside its checks, the write's checks beside its writer, the
// facet sort's ranges). wait() waits for it and rethrows what it threw; the first call only,
// later ones return at once. Where no thread is to be had, the job runs in wait() instead, on
// the caller's thread. An empty job is nothing to wait for.
//
// Invariant: the job reads what its caller holds, so destruction waits for it too (what it
// threw is then dropped: the caller is leaving by an error of its own).
#include <functional>
#include <future>
#include <system_error>
#include <utility>

namespace meshswap::io::detail {

class Beside {
 public:
  explicit Beside(std::function<void()> job) : job_(std::move(job)) {
    if (!job_) return;
    try {
      done_ = std::async(std::launch::async, job_);
    } catch (const std::system_error&) {
      // no thread: done_ stays empty, and wait() runs the job
    }
  }
  Beside(Beside&&) = default;
  Beside& operator=(Beside&&) = delete;
  Beside(const Beside&) = delete;
  Beside& operator=(const Beside&) = delete;
  ~Beside() {
    if (done_.valid()) done_.wait();
  }

  void wait() {
    if (std::exchange(waited_, true) || !job_) return;
    if (done_.valid()) return done_.get();
    job_();
  }

 private:
  std::function<void()> job_;
  std::future<void> done_;
  bool waited_ = false;
};

}  // namespace meshswap::io::detail
