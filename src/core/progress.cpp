#include "wdt/core/progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace wdt {

Progress::Progress(std::string label, std::size_t total, std::string unit, bool enabled)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), enabled_(enabled),
      tty_(::isatty(2) != 0), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

Progress::~Progress() { finish(); }

void Progress::tick(std::size_t n) {
  done_.fetch_add(n);
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  if (tty_) {
    if (now - last_draw_ < std::chrono::milliseconds(200)) return;
    last_draw_ = now;
    draw(false);
  } else if (total_ > 0) {
    const int decile = static_cast<int>(10 * done_.load() / total_);
    if (decile != last_decile_ && decile < 10) {
      last_decile_ = decile;
      draw(false);
    }
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || !enabled_) return;
  finished_ = true;
  draw(true);
}

void Progress::discard() {
  std::lock_guard<std::mutex> lock(mutex_);
  finished_ = true;
}

void Progress::draw(bool final_line) {
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t done = done_.load();
  const double rate = secs > 0 ? static_cast<double>(done) / secs : 0.0;
  char eta[32] = "";
  if (total_ > 0 && rate > 0 && !final_line) {
    std::snprintf(eta, sizeof eta, "  ETA %.0fs", static_cast<double>(total_ - std::min(done, total_)) / rate);
  }
  char line[256];
  if (total_ > 0) {
    std::snprintf(line, sizeof line, "%s  %zu/%zu %s (%.0f%%)  %.1f %s/s  %.1fs%s", label_.c_str(),
                  done, total_, unit_.c_str(), 100.0 * static_cast<double>(done) / static_cast<double>(total_),
                  rate, unit_.c_str(), secs, eta);
  } else {
    std::snprintf(line, sizeof line, "%s  %zu %s  %.1f %s/s  %.1fs", label_.c_str(), done,
                  unit_.c_str(), rate, unit_.c_str(), secs);
  }
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s%s", line, final_line ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

}  // namespace wdt
