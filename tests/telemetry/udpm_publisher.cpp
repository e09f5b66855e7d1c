// Publisher half of udpm_netns_test.sh: publishes a fixed run (test::make_record / make_step)
// from several threads through TelemetryPublisher and prints what it sent.
//   telemetry_udpm_publisher URL EPISODES STEPS STEP_EVERY THREADS PAUSE_US
// Prints "sent progress=P episode=E step=S failed=F"; exits 3 when LCM cannot be initialised.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "telemetry/telemetry_fixtures.hpp"
#include "wdt/core/error.hpp"
#include "wdt/telemetry/publisher.hpp"

int main(int argc, char** argv) {
  if (argc != 7) {
    std::fprintf(stderr, "usage: %s URL EPISODES STEPS STEP_EVERY THREADS PAUSE_US\n", argv[0]);
    return 2;
  }
  const std::string url = argv[1];
  const int episodes = std::atoi(argv[2]);
  const int steps = std::atoi(argv[3]);
  const int every = std::atoi(argv[4]);
  const int n_threads = std::atoi(argv[5]);
  const auto pause = std::chrono::microseconds(std::atoi(argv[6]));
  try {
    wdt::TelemetryPublisher pub(url, wdt::StepRate{every, 0.0});
    std::vector<std::thread> threads;
    for (int t = 0; t < n_threads; ++t)
      threads.emplace_back([&, t] {
        for (int i = t; i < episodes; i += n_threads) {
          for (int s = 0; s < steps; ++s) {
            if (pub.publish_step(wdt::test::make_step(i, s))) std::this_thread::sleep_for(pause);
          }
          pub.publish_episode(wdt::test::make_record(i));
          std::this_thread::sleep_for(pause);
          pub.publish_progress(wdt::test::make_progress(i, episodes));
          std::this_thread::sleep_for(pause);
        }
      });
    for (auto& th : threads) th.join();
    const auto c = pub.counters();
    std::printf("sent progress=%llu episode=%llu step=%llu failed=%llu\n",
                static_cast<unsigned long long>(c.progress),
                static_cast<unsigned long long>(c.episodes),
                static_cast<unsigned long long>(c.steps),
                static_cast<unsigned long long>(c.failed));
    return 0;
  } catch (const wdt::Error& e) {
    std::fprintf(stderr, "telemetry_udpm_publisher: error: %s\n", e.what());
    return 3;
  }
}
