#include "platoon/core/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

using namespace platoon;

TEST(ThreadPool, RunsEveryTaskOnceForAnyThreadCount) {
  for (unsigned threads : {1u, 2u, 3u}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (std::size_t n : {0u, 1u, 7u, 50u}) {
      std::vector<std::atomic<int>> calls(n);
      for (int round = 0; round < 3; ++round) pool.run(n, [&](std::size_t k) { ++calls[k]; });
      for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(calls[k].load(), 3) << "task " << k << ", " << threads << " threads";
    }
  }
}

TEST(ThreadPool, RethrowsATasksExceptionAfterTheOthersFinished) {
  ThreadPool pool(2);
  std::atomic<int> done{0};
  EXPECT_THROW(pool.run(10,
                        [&](std::size_t k) {
                          if (k == 3) throw std::runtime_error("task 3");
                          ++done;
                        }),
               std::runtime_error);
  EXPECT_EQ(done.load(), 9);
  pool.run(4, [&](std::size_t) { ++done; });  // still usable
  EXPECT_EQ(done.load(), 13);
}

TEST(ThreadPool, ZeroMeansTheCoresAvailable) {
  EXPECT_EQ(ThreadPool(0).threads(), ThreadPool::hardwareThreads());
  EXPECT_GE(ThreadPool::hardwareThreads(), 1u);
}
