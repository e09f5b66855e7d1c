#pragma once
/// A fixed pool of worker threads for data-parallel loops. Work is split into index ranges;
/// callers must make each index's result independent of which thread ran it (that is how WDT keeps
/// results identical for any thread count).
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace wdt {

class ThreadPool {
 public:
  /// threads == 0 means std::thread::hardware_concurrency(). threads == 1 runs inline.
  explicit ThreadPool(std::size_t threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  std::size_t size() const { return n_threads_; }

  /// Calls fn(i) for every i in [0, n), in parallel, and returns when all are done. Indices are
  /// handed out dynamically in chunks of `grain`. The first exception thrown is rethrown here.
  void parallel_for(std::size_t n, const std::function<void(std::size_t)>& fn,
                    std::size_t grain = 1);

 private:
  void worker_loop();

  std::size_t n_threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable cv_work_;
  std::condition_variable cv_done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t job_n_ = 0, job_grain_ = 1, next_ = 0, active_ = 0;
  std::size_t generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace wdt
