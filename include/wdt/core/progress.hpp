#pragma once
/// A progress line for long work: "label  done/total  rate/s  ETA". Redrawn in place on a
/// terminal (at most every 0.2 s), printed every 10 % otherwise (CI logs). Thread-safe tick().
#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace wdt {

class Progress {
 public:
  /// total == 0 means unknown. unit names the items ("cells", "episodes").
  Progress(std::string label, std::size_t total, std::string unit = "items", bool enabled = true);
  ~Progress();
  /// Adds n items done and redraws when due.
  void tick(std::size_t n = 1);
  /// Prints the final line (once).
  void finish();
  /// Ends without a final line (the work turned out not to be needed, e.g. a cache hit).
  void discard();
  std::size_t done() const { return done_.load(); }

 private:
  void draw(bool final_line);
  std::string label_, unit_;
  std::size_t total_;
  bool enabled_, tty_, finished_ = false;
  std::atomic<std::size_t> done_{0};
  std::chrono::steady_clock::time_point start_, last_draw_;
  int last_decile_ = -1;
  std::mutex mutex_;
};

}  // namespace wdt
