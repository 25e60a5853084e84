#pragma once
// Kept over kj::Thread, which runs one function: a cavity stream needs the bounded queue in
// order, wait_idle() and the CPU placement below.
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
//
// Where the thread runs: it exists to run beside its caller, so it starts on a CPU other than
// the one its first start() was called on (when the caller may use another), and may go
// anywhere once its first job is done. Left to itself, the kernel on a 2-CPU virtual machine
// at times placed the new thread on its creator's CPU, and woke it there for every job after,
// so the two took turns (Hole's bypass block pattern in bench/linkage_times.cpp with
// --single-remote: 1.25-1.30 times native so, 0.98-1.03 with this).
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
  /// The CPU the thread was kept off until its first job was done, or -1 (no thread yet, or
  /// its caller could use one CPU only).
  int started_away_from() const { return started_away_from_; }

 private:
  void wait_slowly();
  void start_thread();
  void serve(const std::function<void()>& after_first_job);

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> waiting_;  // the jobs to run next, in order
  bool stopping_ = false;
  std::atomic<bool> busy_{false};  // a job waits or runs
  int started_away_from_ = -1;       // set before the thread's first job, then constant
  std::thread thread_;
};

}  // namespace meshswap::api
