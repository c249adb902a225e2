#include "platoon/core/thread_pool.hpp"

#include <sched.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

using namespace platoon;

TEST(ThreadPool, RunsEveryTaskOnceForAnyThreadCount) {
  for (unsigned threads : {1u, 2u, 3u}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (std::size_t n : {0u, 1u, 7u, 50u}) {
      std::vector<std::atomic<int>> calls(n);
      for (int round = 0; round < 3; ++round) pool.run(n, [&](std::size_t k) { ++calls[k]; });
      for (std::size_t k = 0; k < n; ++k)
        EXPECT_EQ(calls[k].load(), 3) << "task " << k << ", " << threads << " threads";
    }
  }
}

TEST(ThreadPool, TwoThreadsRunTwoTasksAtOnce) {
  // Each task waits until the other has started: only a pool that runs them concurrently gets both
  // through (one that ran them one after another would leave the first waiting, until the 60 s
  // safety bound lets it go and the check fails).
  ThreadPool pool(2);
  std::atomic<int> started{0};
  std::atomic<int> met{0};
  pool.run(2, [&](std::size_t) {
    ++started;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (started.load() < 2 && std::chrono::steady_clock::now() < give_up) std::this_thread::yield();
    met += started.load() == 2;
  });
  EXPECT_EQ(met.load(), 2);
}

TEST(ThreadPool, RethrowsATasksExceptionAfterTheOthersFinished) {
  for (unsigned threads : {1u, 2u}) {  // the same for any thread count
    ThreadPool pool(threads);
    std::atomic<int> done{0};
    EXPECT_THROW(pool.run(10,
                          [&](std::size_t k) {
                            if (k == 3) throw std::runtime_error("task 3");
                            ++done;
                          }),
                 std::runtime_error);
    EXPECT_EQ(done.load(), 9) << threads << " threads";
    pool.run(4, [&](std::size_t) { ++done; });  // still usable
    EXPECT_EQ(done.load(), 13) << threads << " threads";
  }
}

TEST(ThreadPool, ZeroMeansTheCoresAvailable) {
  cpu_set_t allowed;
  ASSERT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0);
  EXPECT_EQ(ThreadPool(0).threads(), static_cast<unsigned>(CPU_COUNT(&allowed)));

  // Restricted to one core (as by taskset -c), the pool has one thread whatever the machine has.
  cpu_set_t one;
  CPU_ZERO(&one);
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
    if (CPU_ISSET(cpu, &allowed)) {
      CPU_SET(cpu, &one);
      break;
    }
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
  const unsigned restricted = ThreadPool(0).threads();
  ASSERT_EQ(sched_setaffinity(0, sizeof allowed, &allowed), 0);
  EXPECT_EQ(restricted, 1u);
}
