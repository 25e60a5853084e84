#include "api/background_job.hpp"

#include <pthread.h>
#include <sched.h>

#include <utility>

namespace meshswap::api {

namespace {
// The job this thread runs, if it is a job's thread: its own accessors must not wait for it.
thread_local const BackgroundJob* running_here = nullptr;

// Keeps `thread` off the calling thread's CPU, if `allowed` (the caller's CPUs) holds another;
// returns that CPU, or -1 if it is left alone. A hint only: if the kernel refuses it, nothing
// else changes.
int keep_off_this_cpu(std::thread& thread, cpu_set_t allowed) {
  const int here = sched_getcpu();
  if (here < 0 || !CPU_ISSET(here, &allowed) || CPU_COUNT(&allowed) < 2) return -1;
  CPU_CLR(here, &allowed);
  return pthread_setaffinity_np(thread.native_handle(), sizeof allowed, &allowed) == 0 ? here : -1;
}
}  // namespace

BackgroundJob::~BackgroundJob() {
  if (!thread_.joinable()) return;
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !busy_.load(std::memory_order_relaxed); });
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void BackgroundJob::start(std::function<void()> job) {
  if (!thread_.joinable()) start_thread();
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return waiting_.size() < kQueued; });
    waiting_.push_back(std::move(job));
    busy_.store(true, std::memory_order_relaxed);
  }
  changed_.notify_all();
}

void BackgroundJob::wait_slowly() {
  if (running_here == this) return;
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !busy_.load(std::memory_order_relaxed); });
}

// The thread may use the caller's CPUs (its own, as it inherited them), but until its first
// job is done not the caller's current one (see the header). The job is queued after this
// returns, so the thread frees itself only once the restriction is in place.
void BackgroundJob::start_thread() {
  cpu_set_t callers;
  CPU_ZERO(&callers);
  const bool known = sched_getaffinity(0, sizeof callers, &callers) == 0;
  thread_ = std::thread([this, callers] {  // may throw: nothing is set yet
    serve([&] {
      if (started_away_from_ >= 0) sched_setaffinity(0, sizeof callers, &callers);
    });
  });
  if (known) started_away_from_ = keep_off_this_cpu(thread_, callers);
}

void BackgroundJob::serve(const std::function<void()>& after_first_job) {
  running_here = this;
  bool first = true;
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stopping_ || !waiting_.empty(); });
    if (stopping_) return;
    std::function<void()> job = std::move(waiting_.front());
    waiting_.pop_front();
    const bool room_made = waiting_.size() + 1 == kQueued;
    lock.unlock();
    if (room_made) changed_.notify_all();
    job();
    job = nullptr;  // what it holds goes before it is done
    if (first) after_first_job();
    first = false;
    lock.lock();
    if (waiting_.empty()) {
      busy_.store(false, std::memory_order_release);
      changed_.notify_all();
    }
  }
}

}  // namespace meshswap::api
