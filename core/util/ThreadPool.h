// SPDX-License-Identifier: MIT
#pragma once
// tessera::util::ThreadPool - persistent worker threads (a frame creates no threads).
//
// parallelFor(n, fn) runs fn(worker, item) for item in [0, n), items handed out dynamically (an atomic
// counter), and returns when all are done: a barrier per call. Worker 0 is the calling thread, so a
// pool of 1 runs everything inline. Workers sleep on a condition variable between calls. Not
// re-entrant: one parallelFor at a time, driven from one thread. Exceptions thrown by fn are caught and
// the first one is rethrown from parallelFor after the barrier.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tessera::util {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // threads <= 0: one per hardware thread
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return int(workers_.size()) + 1; }
  void parallelFor(std::size_t count, const std::function<void(int worker, std::size_t item)>& fn);

  static int hardwareThreads();

 private:
  void workerLoop(int worker);
  void runItems(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int, std::size_t)>* job_ = nullptr;
  std::size_t count_ = 0;
  std::atomic<std::size_t> next_{0};
  std::uint64_t generation_ = 0;
  int busy_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace tessera::util
