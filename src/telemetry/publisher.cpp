#include "wdt/telemetry/publisher.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "telemetry/lcm_convert.hpp"
#include "telemetry/lcm_handle.hpp"
#include "wdt/core/error.hpp"

namespace wdt {

std::string resolve_lcm_url(const std::string& url) {
  if (!url.empty()) return url;
  const char* env = std::getenv("LCM_DEFAULT_URL");
  if (env != nullptr && *env != '\0') return env;
  return kLcmDefaultUrl;
}

// ---- StepRateLimiter --------------------------------------------------------------------------

StepRateLimiter::StepRateLimiter(StepRate rate) : rate_(rate) {
  if (rate_.every < 0)
    throw Error("", "lcm-step-every", "must be >= 0, got " + std::to_string(rate_.every));
  if (!std::isfinite(rate_.max_hz) || rate_.max_hz < 0)
    throw Error("", "lcm-step-hz", "must be a finite number >= 0");
}

bool StepRateLimiter::admit(int step, double now_s) {
  if (rate_.every == 0) return false;
  if (step % rate_.every != 0) return false;
  if (rate_.max_hz == 0.0) return true;
  const auto now_ns = static_cast<std::int64_t>(std::llround(now_s * 1e9));
  const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / rate_.max_hz));
  // Lock-free: whichever thread moves next_ns_ forward owns the slot.
  std::int64_t next = next_ns_.load(std::memory_order_relaxed);
  while (now_ns >= next) {
    if (next_ns_.compare_exchange_weak(next, now_ns + period_ns, std::memory_order_relaxed))
      return true;
  }
  return false;
}

// ---- TelemetryPublisher -----------------------------------------------------------------------

namespace {

double monotonic_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

template <class Msg>
std::vector<unsigned char> encode(const Msg& msg) {
  std::vector<unsigned char> buf(static_cast<std::size_t>(msg.getEncodedSize()));
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

}  // namespace

TelemetryPublisher::TelemetryPublisher(const std::string& url, StepRate step_rate)
    : url_(resolve_lcm_url(url)), limiter_(step_rate) {
  lcm_ = std::make_unique<detail::TelemetryLcm>(url_);
  if (!lcm_->lcm.good()) {
    lcm_.reset();
    throw Error("", "telemetry",
                "cannot initialise LCM on '" + url_ +
                    "' (unknown provider, unwritable log, or no multicast route: try "
                    "'sudo ip route add 224.0.0.0/4 dev lo', or --no-lcm)");
  }
}

TelemetryPublisher::~TelemetryPublisher() = default;

bool TelemetryPublisher::send(const char* channel, const void* data, int size,
                              std::atomic<std::uint64_t>& counter) {
  int rc = 0;
  {
    std::lock_guard<std::mutex> lock(publish_mutex_);
    rc = lcm_->lcm.publish(channel, data, static_cast<unsigned int>(size));
  }
  (rc == 0 ? counter : failed_).fetch_add(1, std::memory_order_relaxed);
  return rc == 0;
}

void TelemetryPublisher::publish_progress(const RunProgress& progress) {
  const auto buf = encode(detail::to_lcm(progress, detail::lcm_utime_now()));
  send(kTelemetryProgressChannel, buf.data(), static_cast<int>(buf.size()), progress_);
}

void TelemetryPublisher::publish_episode(const EpisodeRecord& record) {
  const auto buf = encode(detail::to_lcm(record, detail::lcm_utime_now()));
  send(kTelemetryEpisodeChannel, buf.data(), static_cast<int>(buf.size()), episodes_);
}

bool TelemetryPublisher::publish_step(const StepState& state) {
  if (!limiter_.admit(state.step, monotonic_seconds())) {
    steps_skipped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  const auto buf = encode(detail::to_lcm(state, detail::lcm_utime_now()));
  return send(kTelemetryStepChannel, buf.data(), static_cast<int>(buf.size()), steps_);
}

TelemetryCounters TelemetryPublisher::counters() const {
  TelemetryCounters c;
  c.progress = progress_.load(std::memory_order_relaxed);
  c.episodes = episodes_.load(std::memory_order_relaxed);
  c.steps = steps_.load(std::memory_order_relaxed);
  c.steps_skipped = steps_skipped_.load(std::memory_order_relaxed);
  c.failed = failed_.load(std::memory_order_relaxed);
  return c;
}

std::unique_ptr<TelemetryPublisher> make_telemetry_publisher(const TelemetryOptions& options,
                                                             std::string* warning) {
  if (!options.enabled) return nullptr;
  // Bad step limits are a usage error for the caller to report, not a reason to run silently.
  const StepRate rate{options.step_every, options.step_max_hz};
  static_cast<void>(StepRateLimiter(rate));
  try {
    return std::make_unique<TelemetryPublisher>(options.url, rate);
  } catch (const Error& e) {
    if (warning != nullptr) *warning = e.what();
    return nullptr;
  }
}

}  // namespace wdt
