#include "platoon/core/thread_pool.hpp"

#include <sched.h>

#include <algorithm>
#include <utility>

namespace platoon {

unsigned ThreadPool::hardwareThreads() {
  // The cores the calling thread may run on (taskset, a container's cpuset), as nproc counts them:
  // std::thread::hardware_concurrency counts the machine's, and more threads than cores only wait.
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof allowed, &allowed) == 0 && CPU_COUNT(&allowed) > 0)
    return static_cast<unsigned>(CPU_COUNT(&allowed));
  return std::max(1u, std::thread::hardware_concurrency());
}

ThreadPool::ThreadPool(unsigned threads) {
  const unsigned n = threads == 0 ? hardwareThreads() : threads;
  for (unsigned k = 1; k < n; ++k) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (next_ < count_) {
    const std::size_t k = next_++;
    ++running_;
    lock.unlock();
    try {
      (*task_)(k);
    } catch (...) {
      const std::lock_guard<std::mutex> guard(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    lock.lock();
    if (--running_ == 0 && next_ >= count_) done_.notify_all();
  }
}

void ThreadPool::work() {
  unsigned long long seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain();
  }
}

void ThreadPool::run(std::size_t n, const std::function<void(std::size_t)>& task) {
  if (workers_.empty() || n <= 1) {
    // As the workers do: every task runs, the first exception comes out at the end.
    std::exception_ptr first;
    for (std::size_t k = 0; k < n; ++k) {
      try {
        task(k);
      } catch (...) {
        if (!first) first = std::current_exception();
      }
    }
    if (first) std::rethrow_exception(first);
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task, next_ = 0, count_ = n, running_ = 0, error_ = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  drain();
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return next_ >= count_ && running_ == 0; });
  task_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace platoon
