#include "api/background_job.hpp"

#include <utility>

namespace meshswap::api {

namespace {
// The job this thread runs, if it is a job's thread: its own accessors must not wait for it.
thread_local const BackgroundJob* running_here = nullptr;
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
  if (!thread_.joinable()) thread_ = std::thread([this] { serve(); });  // may throw: nothing is set yet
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

void BackgroundJob::serve() {
  running_here = this;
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
    lock.lock();
    if (waiting_.empty()) {
      busy_.store(false, std::memory_order_release);
      changed_.notify_all();
    }
  }
}

}  // namespace meshswap::api
