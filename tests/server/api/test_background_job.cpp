// BackgroundJob (server/api/background_job.hpp): jobs run one at a time, in order, off the
// caller's thread; start() waits only when kQueued jobs wait already; wait_idle returns once
// they are done, and a job may call it on itself.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <thread>
#include <vector>

#include "api/background_job.hpp"

namespace meshswap::api {
namespace {

TEST(BackgroundJob, RunsItsJobsInOrderOnAThreadOfItsOwn) {
  BackgroundJob jobs;
  std::vector<int> order;  // touched by the jobs only, until wait_idle returns
  std::vector<std::thread::id> threads;
  for (int i = 0; i < 200; ++i) {
    jobs.start([&, i] {
      order.push_back(i);
      threads.push_back(std::this_thread::get_id());
    });
  }
  jobs.wait_idle();
  ASSERT_EQ(order.size(), 200u);
  for (int i = 0; i < 200; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
  for (const std::thread::id t : threads) {
    EXPECT_NE(t, std::this_thread::get_id());
    EXPECT_EQ(t, threads.front());
  }
}

TEST(BackgroundJob, StartReturnsWhileTheJobRunsAndWaitIdleWaitsForIt) {
  BackgroundJob jobs;
  std::atomic<bool> release{false};
  bool released = false;  // the job's, until wait_idle returns
  jobs.start([&] {
    // a start that ran the job itself would come back here only after the time is up
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!release.load() && std::chrono::steady_clock::now() < give_up) std::this_thread::yield();
    released = release.load();
  });
  release = true;
  jobs.wait_idle();
  EXPECT_TRUE(released);
}

TEST(BackgroundJob, AJobMayWaitForItselfAndTheNextWaitsForIt) {
  BackgroundJob jobs;
  std::vector<int> order;
  jobs.start([&] {
    jobs.wait_idle();  // on the job's own thread: returns at once
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    order.push_back(1);
  });
  jobs.start([&] { order.push_back(2); });  // queued behind the first
  jobs.wait_idle();
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
}

TEST(BackgroundJob, StartWaitsForRoomOnlyOnceTheQueueIsFull) {
  BackgroundJob jobs;
  std::atomic<bool> release{false};
  std::atomic<int> ran{0};
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  jobs.start([&] {  // runs, and holds the thread until released
    while (!release.load() && std::chrono::steady_clock::now() < give_up) std::this_thread::yield();
  });
  // kQueued - 1 wait behind the one that runs (kQueued, while it has not left the queue)
  for (std::size_t i = 0; i + 1 < BackgroundJob::kQueued; ++i) jobs.start([&] { ++ran; });
  std::atomic<bool> returned{false};
  std::thread late([&] {
    jobs.start([&] { ++ran; });  // the kQueued-th waiting: room once the first left the queue
    jobs.start([&] { ++ran; });  // one more than kQueued: no room either way
    returned = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(returned.load());
  EXPECT_EQ(ran.load(), 0);
  release = true;
  late.join();
  jobs.wait_idle();
  EXPECT_TRUE(returned.load());
  EXPECT_EQ(ran.load(), static_cast<int>(BackgroundJob::kQueued) + 1);
}

TEST(BackgroundJob, GoingAwayWaitsForTheJobInFlight) {
  bool done = false;
  {
    std::optional<BackgroundJob> jobs(std::in_place);
    jobs->start([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      done = true;
    });
    jobs.reset();
    EXPECT_TRUE(done);
  }
  BackgroundJob never_started;  // no job, no thread: goes away at once
}

}  // namespace
}  // namespace meshswap::api
