#pragma once
// A fixed set of worker threads for one parallel loop at a time: run(n, task) calls task(0..n-1),
// spread over the workers and the calling thread, and returns when every call has returned. Tasks
// that touch disjoint data give the same results for any thread count.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace platoon {

class ThreadPool {
 public:
  /// @param threads threads running tasks, the caller's included (0: the cores available)
  explicit ThreadPool(unsigned threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Calls task(k) for k = 0..n-1 and waits for all of them; every task runs, then the first
  /// exception a task threw is rethrown.
  void run(std::size_t n, const std::function<void(std::size_t)>& task);
  unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }

  /// The cores the calling thread may run on, its CPU affinity (at least 1).
  static unsigned hardwareThreads();

 private:
  void work();
  void drain();  // runs tasks of the current loop until none is left

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* task_{nullptr};
  std::size_t next_{0}, count_{0}, running_{0};
  unsigned long long generation_{0};
  bool stop_{false};
  std::exception_ptr error_;
};

}  // namespace platoon
