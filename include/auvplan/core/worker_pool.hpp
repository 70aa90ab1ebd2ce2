#pragma once
// A fixed set of threads that run one indexed job at a time: the Python module's VecAuvEnv
// steps its environments on them (python/env_bindings.cpp). Threads are made once, so a step costs
// a wake-up, not a spawn; and a thread spins for a short while before it sleeps, because a vector
// step comes every few tens of microseconds and a futex wake-up costs about as much as an env step.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace auvplan {

class WorkerPool {
 public:
  /// `threads` >= 1 threads in all: the caller of run() is one of them.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const noexcept { return static_cast<int>(workers_.size()) + 1; }

  /// Calls job(i) for every i in [0, n) and returns when all are done. Thread t takes the
  /// contiguous block t of the range, so which thread runs an index is fixed by n alone.
  /// Every job runs even when others throw; the first exception caught is rethrown here once
  /// all have finished.
  void run(int n, const std::function<void(int)>& job);

 private:
  void work(int thread);
  void run_block(int thread) noexcept;

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable finished_;
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> busy_{0};
  std::atomic<bool> stopping_{false};
  std::exception_ptr error_;
};

}  // namespace auvplan
