#pragma once
// BackgroundJob: runs jobs one at a time on a thread of its own, so that the caller can go on
// with its next piece of work while the last one is done — a cavity stream's batch is applied
// here while the client makes the next (Mesh.streamCavities is unanswered).
//
// Invariants:
//   - at most one job runs, and jobs run in the order they were started: start() first waits
//     for the job before;
//   - while a job runs, only its thread may touch what the job touches; any other thread
//     first calls wait_idle(), which returns once no job runs (on the job's own thread it
//     returns at once, so that a job may use the accessors that wait);
//   - everything a job wrote is visible to the thread wait_idle() returned on.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace meshswap::api {

class BackgroundJob {
 public:
  BackgroundJob() = default;
  /// Waits for the job in flight, then stops the thread.
  ~BackgroundJob();
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  /// Waits for the job before, then runs this one on the thread (started at the first job).
  /// The job must not throw (it reports its own failures where its caller will look): one
  /// that does ends the process, as a bug.
  void start(std::function<void()> job);
  /// Returns once no job runs.
  void wait_idle() {
    if (busy_.load(std::memory_order_acquire)) wait_slowly();
  }

 private:
  void wait_slowly();
  void serve();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::function<void()> job_;  // the job to run next; empty when none waits
  bool stopping_ = false;
  std::atomic<bool> busy_{false};  // a job waits or runs
  std::thread thread_;
};

}  // namespace meshswap::api
