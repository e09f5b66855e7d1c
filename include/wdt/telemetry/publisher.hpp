#pragma once
/// Live telemetry of a benchmark run over LCM (docs/telemetry.md).
/// Three channels carry the wdt_lcm types generated from lcmtypes/*.lcm: run progress, every
/// episode's summary, and rate-limited per-step state. LCM itself stays in src/telemetry.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "wdt/eval/records.hpp"

namespace wdt {

/// Channel of wdt_lcm.progress_t (one message per publish_progress call).
inline constexpr const char* kTelemetryProgressChannel = "WDT_PROGRESS";
/// Channel of wdt_lcm.episode_t (one message per finished episode).
inline constexpr const char* kTelemetryEpisodeChannel = "WDT_EPISODE";
/// Channel of wdt_lcm.step_t (per primitive step, after the rate limiter).
inline constexpr const char* kTelemetryStepChannel = "WDT_STEP";
/// LCM's own default URL: multicast on the host only (ttl=0).
inline constexpr const char* kLcmDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";

/// The URL a publisher with `url` opens: `url` itself when not empty, else the LCM_DEFAULT_URL
/// environment variable when set and not empty, else kLcmDefaultUrl.
std::string resolve_lcm_url(const std::string& url);

/// Which per-step states are sent. A step passes when both limits admit it.
struct StepRate {
  int every = 1;        ///< send steps whose index is a multiple of `every` (per episode); 0 = no steps
  double max_hz = 0.0;  ///< at most this many step messages per second over the whole run; 0 = no cap
};

/// Decides which steps go out. Thread-safe (lock-free); the clock is passed in so that tests and
/// the publisher agree on time.
class StepRateLimiter {
 public:
  /// Throws wdt::Error when rate.every < 0 or rate.max_hz < 0 or not finite.
  explicit StepRateLimiter(StepRate rate);
  /// True when the step with index `step` (0-based, within its episode) at time `now_s`
  /// (seconds on any monotonic clock) should be sent; an admitted step starts the next
  /// 1/max_hz interval.
  bool admit(int step, double now_s);
  /// The limits in force.
  const StepRate& rate() const { return rate_; }

 private:
  StepRate rate_;
  std::atomic<std::int64_t> next_ns_{INT64_MIN};  ///< earliest time (ns) of the next step under max_hz
};

/// Messages handed to LCM since construction (sent) and those not (skipped by the step limiter,
/// or failed: LCM's publish returned an error).
struct TelemetryCounters {
  std::uint64_t progress = 0;       ///< WDT_PROGRESS messages sent
  std::uint64_t episodes = 0;       ///< WDT_EPISODE messages sent
  std::uint64_t steps = 0;          ///< WDT_STEP messages sent
  std::uint64_t steps_skipped = 0;  ///< steps dropped by the rate limiter
  std::uint64_t failed = 0;         ///< publish calls LCM reported as failed (any channel)
  /// progress + episodes + steps.
  std::uint64_t sent() const { return progress + episodes + steps; }
};

namespace detail {
struct TelemetryLcm;  // owns the lcm::LCM instance (src/telemetry/lcm_handle.hpp)
}

/// Publishes run telemetry on one LCM URL. All publish_* calls are thread-safe: the benchmark
/// runner calls them from its worker threads. A failed LCM publish is counted, never thrown:
/// telemetry must not stop a run.
class TelemetryPublisher {
 public:
  /// Opens LCM on resolve_lcm_url(url) ("" = LCM_DEFAULT_URL or LCM's default). Throws wdt::Error
  /// with a one-line message when LCM cannot be initialised (unknown provider, no multicast
  /// route, unwritable log file); callers turn it into a warning and run without telemetry.
  explicit TelemetryPublisher(const std::string& url = "", StepRate step_rate = {});
  ~TelemetryPublisher();
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  /// Sends one wdt_lcm.progress_t on WDT_PROGRESS.
  void publish_progress(const RunProgress& progress);
  /// Sends one wdt_lcm.episode_t on WDT_EPISODE: the record's summary fields, its path end points,
  /// true path length and final drift (not the full paths).
  void publish_episode(const EpisodeRecord& record);
  /// Sends one wdt_lcm.step_t on WDT_STEP when the rate limiter admits it; returns whether it was
  /// admitted and LCM accepted it.
  bool publish_step(const StepState& state);

  /// Counters so far (each field read atomically; the set is not a snapshot under load).
  TelemetryCounters counters() const;
  /// The URL LCM was opened on (after resolve_lcm_url).
  const std::string& url() const { return url_; }
  /// The step limits in force.
  const StepRate& step_rate() const { return limiter_.rate(); }

  /// The LCM instance, for in-process subscribers on memq:// (tests, src/ only).
  detail::TelemetryLcm& lcm_handle() { return *lcm_; }

 private:
  bool send(const char* channel, const void* data, int size, std::atomic<std::uint64_t>& counter);

  std::string url_;
  std::unique_ptr<detail::TelemetryLcm> lcm_;
  std::mutex publish_mutex_;  ///< serialises LCM publish (providers differ in thread safety)
  StepRateLimiter limiter_;
  std::atomic<std::uint64_t> progress_{0}, episodes_{0}, steps_{0}, steps_skipped_{0}, failed_{0};
};

/// Telemetry settings of an app: `--lcm URL`, `--no-lcm`, `--lcm-step-every N`, `--lcm-step-hz HZ`.
struct TelemetryOptions {
  std::string url;        ///< "" = LCM_DEFAULT_URL or kLcmDefaultUrl
  bool enabled = true;    ///< false with --no-lcm
  int step_every = 1;     ///< StepRate::every (0 = no per-step messages)
  double step_max_hz = 0; ///< StepRate::max_hz (0 = no cap)
};

/// Adds the telemetry options to a CLI11 app (templated so this header does not need CLI11; any
/// App with CLI11's add_option/add_flag works).
template <class App>
void add_telemetry_options(App& app, TelemetryOptions& options) {
  app.add_option("--lcm", options.url,
                 "LCM URL for live telemetry (default: $LCM_DEFAULT_URL or " +
                     std::string(kLcmDefaultUrl) + ")");
  app.add_flag_function(
      "--no-lcm", [&options](std::int64_t n) { options.enabled = n <= 0; },
      "do not publish telemetry");
  app.add_option("--lcm-step-every", options.step_every,
                 "publish every Nth step of each episode on WDT_STEP (0 = no steps)");
  app.add_option("--lcm-step-hz", options.step_max_hz,
                 "at most this many WDT_STEP messages per second (0 = no cap)");
}

/// The publisher `options` ask for, or nullptr when telemetry is disabled or LCM cannot be
/// initialised; in the latter case `*warning` (when given) receives the one-line reason.
/// Throws wdt::Error for invalid step limits (a usage error).
std::unique_ptr<TelemetryPublisher> make_telemetry_publisher(const TelemetryOptions& options,
                                                             std::string* warning = nullptr);

}  // namespace wdt
