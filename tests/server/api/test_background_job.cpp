// BackgroundJob (server/api/background_job.hpp): jobs run one at a time, in order, off the
// caller's thread; start() waits only when kQueued jobs wait already; wait_idle returns once
// they are done, and a job may call it on itself. The thread runs its first job off the CPU
// of its first caller (where the caller may use another), then on any of the caller's CPUs.
#include <gtest/gtest.h>
#include <sched.h>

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

cpu_set_t this_threads_cpus() {
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  EXPECT_EQ(sched_getaffinity(0, sizeof cpus, &cpus), 0);
  return cpus;
}

TEST(BackgroundJob, RunsItsFirstJobOffItsCallersCpu) {
  const cpu_set_t callers = this_threads_cpus();
  if (CPU_COUNT(&callers) < 2) GTEST_SKIP() << "this thread may use one CPU only";
  if (sched_setaffinity(0, sizeof callers, &callers) != 0) GTEST_SKIP() << "the kernel refuses CPU affinity here";
  BackgroundJob jobs;
  EXPECT_EQ(jobs.started_away_from(), -1);  // no thread yet
  int ran_on = -1;
  cpu_set_t first_jobs{};
  jobs.start([&] {
    ran_on = sched_getcpu();
    first_jobs = this_threads_cpus();
  });
  jobs.wait_idle();
  const int away = jobs.started_away_from();
  ASSERT_GE(away, 0);
  EXPECT_TRUE(CPU_ISSET(away, &callers));
  EXPECT_NE(ran_on, away);
  cpu_set_t expected = callers;
  CPU_CLR(away, &expected);
  EXPECT_TRUE(CPU_EQUAL(&first_jobs, &expected));
}

TEST(BackgroundJob, RunsItsLaterJobsOnAnyOfItsCallersCpus) {
  const cpu_set_t callers = this_threads_cpus();
  BackgroundJob jobs;
  cpu_set_t second_jobs{};
  jobs.start([] {});
  jobs.start([&] { second_jobs = this_threads_cpus(); });
  jobs.wait_idle();
  EXPECT_TRUE(CPU_EQUAL(&second_jobs, &callers));
}

}  // namespace
}  // namespace meshswap::api
