// wdt_lcm_echo: subscribes to the WDT telemetry channels on an LCM URL and prints one line per
// message (a terminal alternative to lcm-spy that needs no Java). Also used by the udpm test.

// GCC 12 at -O2 reports a false "potential null pointer dereference" inside CLI11's string
// splitting (CLI/StringTools.hpp, inlined std::string code); it is not in this file's code.
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <lcm/lcm-cpp.hpp>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

#include "telemetry/lcm_convert.hpp"
#include "wdt/core/cli.hpp"
#include "wdt/core/error.hpp"
#include "wdt/telemetry/publisher.hpp"

namespace {

struct Echo {
  bool quiet = false;
  std::int64_t progress = 0, episodes = 0, steps = 0, undecodable = 0;

  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    const std::string line =
        wdt::detail::format_telemetry_line(channel, rbuf->data, static_cast<int>(rbuf->data_size));
    if (line.empty()) {
      ++undecodable;
      if (!quiet) std::printf("%s: %u bytes that do not decode\n", channel.c_str(), rbuf->data_size);
    } else {
      if (channel == wdt::kTelemetryProgressChannel) ++progress;
      if (channel == wdt::kTelemetryEpisodeChannel) ++episodes;
      if (channel == wdt::kTelemetryStepChannel) ++steps;
      if (!quiet) std::printf("%s\n", line.c_str());
    }
    if (!quiet) std::fflush(stdout);
  }
  std::int64_t total() const { return progress + episodes + steps + undecodable; }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Print the WDT telemetry (WDT_PROGRESS, WDT_EPISODE, WDT_STEP) on an LCM URL"};
  std::string url;
  std::int64_t count = 0;
  double timeout_s = 0;
  double idle_s = 0;
  bool quiet = false;
  std::string ready_file;
  app.add_option("--lcm", url, "LCM URL (default: $LCM_DEFAULT_URL or " +
                                   std::string(wdt::kLcmDefaultUrl) + ")");
  wdt::BoundedOptions bounded;
  bounded.add(app, "--count", count, std::int64_t{0}, std::int64_t{1'000'000'000'000},
              "exit after this many messages (0 = run until stopped)");
  bounded.add(app, "--timeout", timeout_s, 0.0, 1e7, "exit after this many seconds (0 = never)");
  bounded.add(app, "--idle", idle_s, 0.0, 1e7,
              "exit once this many seconds pass without a message, after the first (0 = never)");
  app.add_flag("--quiet,-q", quiet, "print only the summary line");
  app.add_option("--ready-file", ready_file,
                 "create this file once subscribed (lets scripts start the publisher after)");
  if (const auto rc = wdt::parse_command_line(app, "wdt_lcm_echo", argc, argv)) return *rc;

  return wdt::run_tool("wdt_lcm_echo", [&] {
    bounded.check();
    const std::string resolved = wdt::resolve_lcm_url(url);
    lcm::LCM lcm(resolved);
    if (!lcm.good())
      throw wdt::Error("", "lcm", "cannot initialise LCM on '" + resolved +
                                      "' (no multicast route? try 'sudo ip route add 224.0.0.0/4 "
                                      "dev lo')");
    Echo echo;
    echo.quiet = quiet;
    lcm.subscribe("WDT_.*", &Echo::on_message, &echo);
    if (!ready_file.empty()) {
      std::FILE* f = std::fopen(ready_file.c_str(), "w");
      if (f == nullptr) throw wdt::Error(ready_file, "", "cannot create the ready file");
      std::fclose(f);
    }
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto last = start;
    const auto seconds_since = [](Clock::time_point t) {
      return std::chrono::duration<double>(Clock::now() - t).count();
    };
    while (count == 0 || echo.total() < count) {
      if (timeout_s > 0 && seconds_since(start) >= timeout_s) break;
      if (idle_s > 0 && echo.total() > 0 && seconds_since(last) >= idle_s) break;
      const int rc = lcm.handleTimeout(100);
      if (rc < 0) {
        if (resolved.rfind("file://", 0) == 0) break;  // end of a log being read back
        throw wdt::Error("", "lcm", "handle failed on '" + resolved + "'");
      }
      if (rc > 0) last = Clock::now();
    }
    std::printf("received progress=%lld episode=%lld step=%lld undecodable=%lld\n",
                static_cast<long long>(echo.progress), static_cast<long long>(echo.episodes),
                static_cast<long long>(echo.steps), static_cast<long long>(echo.undecodable));
    return 0;
  });
}
