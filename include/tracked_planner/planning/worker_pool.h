#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tracked_planner::planning {

/// @brief A fixed set of threads that run the iterations of a parallel loop.
///
/// With one worker the loop runs on the calling thread. Iteration i always runs exactly once;
/// which thread runs it is not fixed, so each iteration must write only its own outputs.
class WorkerPool {
 public:
  /// @brief A pool with `workers` threads in all, counting the caller (so workers - 1 spawned).
  explicit WorkerPool(int workers);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// @brief Runs fn(0) ... fn(count - 1) across the threads and returns when all are done.
  void parallelFor(std::size_t count, const std::function<void(std::size_t)>& fn);

  /// @brief Threads in all, the caller included.
  int size() const { return static_cast<int>(threads_.size()) + 1; }

 private:
  void workerLoop();
  void runIterations();

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t count_ = 0;
  std::size_t next_ = 0;
  std::size_t finished_ = 0;
  std::size_t generation_ = 0;
  bool stop_ = false;
};

}  // namespace tracked_planner::planning
