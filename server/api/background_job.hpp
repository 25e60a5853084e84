#pragma once
// BackgroundJob: runs jobs one at a time, in order, on a thread of its own, so that the
// caller can go on with its next pieces of work while the earlier ones are done — a cavity
// stream's batches are applied here while the client makes the next ones
// (Mesh.streamCavities is unanswered).
//
// Invariants:
//   - at most one job runs, and jobs run in the order they were started; at most kQueued
//     wait behind the one that runs (start() waits for room), so that a caller much faster
//     than its jobs is held back instead of queueing without bound;
//   - while a job waits or runs, only the job's thread may touch what it touches; any other
//     thread first calls wait_idle(), which returns once no job waits or runs (on the job's
//     own thread it returns at once, so that a job may use the accessors that wait);
//   - everything a job wrote is visible to the thread wait_idle() returned on.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace meshswap::api {

class BackgroundJob {
 public:
  /// Jobs that may wait behind the one that runs.
  static constexpr std::size_t kQueued = 8;

  BackgroundJob() = default;
  /// Waits for the jobs started, then stops the thread.
  ~BackgroundJob();
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  /// Queues this job behind the ones started before (waiting for room first), to run on the
  /// thread (started at the first job). The job must not throw (it reports its own failures
  /// where its caller will look): one that does ends the process, as a bug.
  void start(std::function<void()> job);
  /// Returns once no job waits or runs.
  void wait_idle() {
    if (busy_.load(std::memory_order_acquire)) wait_slowly();
  }

 private:
  void wait_slowly();
  void serve();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> waiting_;  // the jobs to run next, in order
  bool stopping_ = false;
  std::atomic<bool> busy_{false};  // a job waits or runs
  std::thread thread_;
};

}  // namespace meshswap::api
