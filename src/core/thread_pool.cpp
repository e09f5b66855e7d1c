#include "wdt/core/thread_pool.hpp"

#include <algorithm>
#include <exception>

namespace wdt {

ThreadPool::ThreadPool(std::size_t threads) {
  n_threads_ = threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads;
  // The calling thread works too, so spawn n - 1 helpers.
  for (std::size_t i = 1; i < n_threads_; ++i) workers_.emplace_back([this] { worker_loop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_work_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::parallel_for(std::size_t n, const std::function<void(std::size_t)>& fn,
                              std::size_t grain) {
  if (n == 0) return;
  grain = std::max<std::size_t>(1, grain);
  if (n_threads_ == 1 || n <= grain) {
    for (std::size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  job_ = &fn;
  job_n_ = n;
  job_grain_ = grain;
  next_ = 0;
  active_ = 0;
  error_ = nullptr;
  ++generation_;
  cv_work_.notify_all();
  // The caller takes chunks as well.
  while (next_ < job_n_) {
    const std::size_t begin = next_;
    const std::size_t end = std::min(job_n_, begin + job_grain_);
    next_ = end;
    ++active_;
    lock.unlock();
    try {
      for (std::size_t i = begin; i < end; ++i) fn(i);
    } catch (...) {
      lock.lock();
      if (!error_) error_ = std::current_exception();
      next_ = job_n_;
      --active_;
      continue;
    }
    lock.lock();
    --active_;
  }
  cv_done_.wait(lock, [this] { return active_ == 0; });
  job_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

void ThreadPool::worker_loop() {
  std::size_t seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_work_.wait(lock, [&] { return stop_ || (job_ != nullptr && generation_ != seen); });
    if (stop_) return;
    seen = generation_;
    while (job_ != nullptr && next_ < job_n_) {
      const std::size_t begin = next_;
      const std::size_t end = std::min(job_n_, begin + job_grain_);
      next_ = end;
      ++active_;
      const auto* fn = job_;
      lock.unlock();
      try {
        for (std::size_t i = begin; i < end; ++i) (*fn)(i);
      } catch (...) {
        lock.lock();
        if (!error_) error_ = std::current_exception();
        next_ = job_n_;
        --active_;
        cv_done_.notify_all();
        continue;
      }
      lock.lock();
      --active_;
      cv_done_.notify_all();
    }
  }
}

}  // namespace wdt
