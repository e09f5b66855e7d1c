// GCC 12 at -O2 reports a false "potential null pointer dereference" inside CLI11's string
// splitting (CLI/StringTools.hpp); it is not in this file's code.
#pragma GCC diagnostic ignored "-Wnull-dereference"

#include "wdt/telemetry/publisher.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <thread>
#include <vector>

#include "telemetry/lcm_convert.hpp"
#include "telemetry/lcm_handle.hpp"
#include "telemetry/telemetry_fixtures.hpp"
#include "wdt/core/error.hpp"
#include "wdt_lcm/episode_t.hpp"
#include "wdt_lcm/progress_t.hpp"
#include "wdt_lcm/step_t.hpp"

namespace wdt {
namespace {

using test::admitted_steps;
using test::make_progress;
using test::make_record;
using test::make_step;

// Decoded messages, by channel.
struct Received {
  std::vector<wdt_lcm::progress_t> progress;
  std::vector<wdt_lcm::episode_t> episodes;
  std::vector<wdt_lcm::step_t> steps;
  int other = 0;

  void add(const std::string& channel, const void* data, int size) {
    const auto decode = [&](auto& vec) {
      typename std::remove_reference_t<decltype(vec)>::value_type m{};
      ASSERT_EQ(m.decode(data, 0, size), size) << channel;
      vec.push_back(m);
    };
    if (channel == kTelemetryProgressChannel)
      decode(progress);
    else if (channel == kTelemetryEpisodeChannel)
      decode(episodes);
    else if (channel == kTelemetryStepChannel)
      decode(steps);
    else
      ++other;
  }
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    add(channel, rbuf->data, static_cast<int>(rbuf->data_size));
  }
};

// Publishes n episodes of `steps` steps each, with one progress message per episode.
void publish_run(TelemetryPublisher& pub, int n, int steps) {
  for (int i = 0; i < n; ++i) {
    for (int s = 0; s < steps; ++s) pub.publish_step(make_step(i, s));
    pub.publish_episode(make_record(i));
    pub.publish_progress(make_progress(i, n));
  }
}

// Drains an in-process (memq://) LCM without blocking.
void drain(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

void expect_episode(const wdt_lcm::episode_t& m, int i) {
  SCOPED_TRACE("episode " + std::to_string(i));
  EXPECT_EQ(m.version, wdt_lcm::episode_t::VERSION);
  EXPECT_EQ(m.key.method, "m" + std::to_string(i % 3));
  EXPECT_EQ(m.key.map, "P");
  EXPECT_EQ(m.key.target_id, 1 + i % 10);
  EXPECT_EQ(m.key.seed, i);
  EXPECT_EQ(m.category, i % 3);
  EXPECT_EQ(m.success != 0, i % 2 == 0);
  EXPECT_EQ(m.actions, 10 + i);
  EXPECT_EQ(m.fewest_actions, 8);
  EXPECT_DOUBLE_EQ(m.npl, (10.0 + i) / 8.0);
  EXPECT_DOUBLE_EQ(m.spl, i % 2 == 0 ? 8.0 / (10.0 + i) : 0.0);
  EXPECT_EQ(m.collisions, i % 4);
  EXPECT_DOUBLE_EQ(m.final_distance, 0.25 * i);
  EXPECT_DOUBLE_EQ(m.wall_seconds, 0.001 * i);
  EXPECT_EQ(m.n_poses, 3);
  EXPECT_DOUBLE_EQ(m.start_pose.x, i);
  EXPECT_DOUBLE_EQ(m.final_true_pose.x, i + 3.0);
  EXPECT_DOUBLE_EQ(m.final_true_pose.y, 4.0);
  EXPECT_DOUBLE_EQ(m.final_true_pose.phi, 1.5);
  EXPECT_DOUBLE_EQ(m.final_estimated_pose.y, 4.4);
  EXPECT_DOUBLE_EQ(m.true_path_length_m, 7.0);    // 3 + 4
  EXPECT_NEAR(m.final_drift_m, 0.5, 1e-12);        // hypot(0.3, 0.4)
}

void expect_step(const wdt_lcm::step_t& m, int i, int s) {
  SCOPED_TRACE("episode " + std::to_string(i) + " step " + std::to_string(s));
  EXPECT_EQ(m.version, wdt_lcm::step_t::VERSION);
  EXPECT_EQ(m.key.seed, i);
  EXPECT_EQ(m.step, s);
  EXPECT_DOUBLE_EQ(m.true_pose.x, 1.0 * i);
  EXPECT_DOUBLE_EQ(m.true_pose.y, 0.5 * s);
  EXPECT_DOUBLE_EQ(m.estimated_pose.phi, 0.01 * s + 0.02);
  EXPECT_EQ(m.action, s % 3);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(m.aoa_rad[k], static_cast<float>(100 * k + s));
    EXPECT_EQ(m.aod_rad[k], static_cast<float>(100 * (5 + k) + s));
    EXPECT_EQ(m.snr_db[k], static_cast<float>(100 * (10 + k) + s));
  }
  EXPECT_EQ(m.n_paths, s % 6);
  EXPECT_EQ(m.link_state, (i + s) % 3);
  EXPECT_EQ(m.outage != 0, s % 7 == 0);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(m.reflections[k], (k + s) % 4);
    EXPECT_EQ(m.transmissions[k], (k + 2 * s) % 3);
    EXPECT_EQ(m.diffractions[k], (k + i) % 2);
  }
}

// ---- URL and options ---------------------------------------------------------------------------

TEST(TelemetryUrl, ExplicitThenEnvironmentThenLcmDefault) {
  ::unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(resolve_lcm_url(""), "udpm://239.255.76.67:7667?ttl=0");
  ::setenv("LCM_DEFAULT_URL", "memq://", 1);
  EXPECT_EQ(resolve_lcm_url(""), "memq://");
  EXPECT_EQ(resolve_lcm_url("file:///tmp/x.lcmlog?mode=w"), "file:///tmp/x.lcmlog?mode=w");
  ::setenv("LCM_DEFAULT_URL", "", 1);
  EXPECT_EQ(resolve_lcm_url(""), kLcmDefaultUrl);
  ::unsetenv("LCM_DEFAULT_URL");
}

TEST(TelemetryUrl, PublisherOpensTheEnvironmentUrl) {
  ::setenv("LCM_DEFAULT_URL", "memq://", 1);
  TelemetryPublisher pub("");
  ::unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(pub.url(), "memq://");
}

TEST(TelemetryPublisher, UnknownProviderThrowsOneLineError) {
  try {
    TelemetryPublisher pub("nosuchprovider://x");
    FAIL() << "expected wdt::Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("nosuchprovider://x"), std::string::npos) << what;
    EXPECT_NE(what.find("cannot initialise LCM"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(TelemetryOptions, CliFlagsFillTheStruct) {
  CLI::App app;
  TelemetryOptions opt;
  add_telemetry_options(app, opt);
  app.parse("--lcm memq:// --lcm-step-every 5 --lcm-step-hz 2.5", false);
  EXPECT_EQ(opt.url, "memq://");
  EXPECT_EQ(opt.step_every, 5);
  EXPECT_DOUBLE_EQ(opt.step_max_hz, 2.5);
  EXPECT_TRUE(opt.enabled);

  CLI::App app2;
  TelemetryOptions opt2;
  add_telemetry_options(app2, opt2);
  app2.parse("--no-lcm", false);
  EXPECT_FALSE(opt2.enabled);
  EXPECT_EQ(opt2.step_every, 1);
}

TEST(TelemetryOptions, MakePublisherHonoursDisabledAndReportsFailures) {
  TelemetryOptions off;
  off.enabled = false;
  off.url = "memq://";
  EXPECT_EQ(make_telemetry_publisher(off), nullptr);

  TelemetryOptions bad;
  bad.url = "nosuchprovider://";
  std::string warning;
  EXPECT_EQ(make_telemetry_publisher(bad, &warning), nullptr);
  EXPECT_NE(warning.find("nosuchprovider://"), std::string::npos) << warning;

  TelemetryOptions ok;
  ok.url = "memq://";
  ok.step_every = 4;
  auto pub = make_telemetry_publisher(ok);
  ASSERT_NE(pub, nullptr);
  EXPECT_EQ(pub->step_rate().every, 4);

  TelemetryOptions negative;
  negative.url = "memq://";
  negative.step_every = -1;
  EXPECT_THROW(make_telemetry_publisher(negative), Error);
}

// ---- rate limiter ------------------------------------------------------------------------------

TEST(StepRateLimiter, EveryNthStepOfEachEpisode) {
  StepRateLimiter every3(StepRate{3, 0.0});
  std::vector<int> admitted;
  for (int s = 0; s < 10; ++s)
    if (every3.admit(s, 0.0)) admitted.push_back(s);
  EXPECT_EQ(admitted, (std::vector<int>{0, 3, 6, 9}));

  StepRateLimiter off(StepRate{0, 0.0});
  for (int s = 0; s < 10; ++s) EXPECT_FALSE(off.admit(s, 1.0 * s));

  StepRateLimiter all(StepRate{1, 0.0});
  for (int s = 0; s < 10; ++s) EXPECT_TRUE(all.admit(s, 0.0));
}

TEST(StepRateLimiter, MaxHzKeepsOnePerPeriod) {
  StepRateLimiter hz10(StepRate{1, 10.0});  // one step per 0.1 s
  EXPECT_TRUE(hz10.admit(0, 5.00));
  EXPECT_FALSE(hz10.admit(1, 5.05));
  EXPECT_FALSE(hz10.admit(2, 5.0999));
  EXPECT_TRUE(hz10.admit(3, 5.10));   // exactly one period later
  EXPECT_FALSE(hz10.admit(4, 5.15));
  EXPECT_TRUE(hz10.admit(5, 5.35));   // the next period starts at the admitted step, not on a grid
  EXPECT_FALSE(hz10.admit(6, 5.44));
  EXPECT_TRUE(hz10.admit(7, 5.45));

  // Both limits: odd steps never pass, even ones only once per 0.1 s.
  StepRateLimiter both(StepRate{2, 10.0});
  EXPECT_FALSE(both.admit(1, 0.0));
  EXPECT_TRUE(both.admit(2, 0.0));
  EXPECT_FALSE(both.admit(4, 0.05));
  EXPECT_FALSE(both.admit(5, 0.2));  // rejected by every, must not consume the slot
  EXPECT_TRUE(both.admit(6, 0.2));
}

TEST(StepRateLimiter, MaxHzAcrossThreadsAdmitsOnePerPeriod) {
  // 4 threads offer 1000 steps each at the same instant; the threads of one instant are joined
  // before the next, so exactly one offer may pass per period, whatever the interleaving.
  StepRateLimiter hz(StepRate{1, 1.0});
  const auto offers_passed = [&hz](double now_s) {
    std::atomic<int> passed{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
      threads.emplace_back([&] {
        for (int k = 0; k < 1000; ++k)
          if (hz.admit(k, now_s)) passed.fetch_add(1);
      });
    for (auto& th : threads) th.join();
    return passed.load();
  };
  EXPECT_EQ(offers_passed(0.0), 1);
  EXPECT_EQ(offers_passed(0.5), 0);
  EXPECT_EQ(offers_passed(1.0), 1);
  EXPECT_EQ(offers_passed(1.99), 0);
  EXPECT_EQ(offers_passed(2.0), 1);
}

TEST(StepRateLimiter, RejectsBadLimits) {
  EXPECT_THROW(StepRateLimiter(StepRate{-1, 0.0}), Error);
  EXPECT_THROW(StepRateLimiter(StepRate{1, -2.0}), Error);
  EXPECT_THROW(StepRateLimiter(StepRate{1, std::nan("")}), Error);
}

// ---- (a) memq:// in process --------------------------------------------------------------------

TEST(TelemetryMemq, EveryMessageArrivesAndDecodes) {
  constexpr int kEpisodes = 7, kSteps = 20, kEvery = 4;
  TelemetryPublisher pub("memq://", StepRate{kEvery, 0.0});
  Received rx;
  lcm::LCM& lcm = pub.lcm_handle().lcm;
  lcm.subscribe("WDT_.*", &Received::on_message, &rx);

  const auto t0 = detail::lcm_utime_now();
  publish_run(pub, kEpisodes, kSteps);
  const auto t1 = detail::lcm_utime_now();
  drain(lcm);

  const int steps_per_episode = admitted_steps(kSteps, kEvery);  // 0, 4, 8, 12, 16
  ASSERT_EQ(steps_per_episode, 5);
  const auto c = pub.counters();
  EXPECT_EQ(c.progress, kEpisodes);
  EXPECT_EQ(c.episodes, kEpisodes);
  EXPECT_EQ(c.steps, kEpisodes * steps_per_episode);
  EXPECT_EQ(c.steps_skipped, kEpisodes * (kSteps - steps_per_episode));
  EXPECT_EQ(c.failed, 0u);
  EXPECT_EQ(c.sent(), c.progress + c.episodes + c.steps);

  ASSERT_EQ(rx.progress.size(), static_cast<std::size_t>(kEpisodes));
  ASSERT_EQ(rx.episodes.size(), static_cast<std::size_t>(kEpisodes));
  ASSERT_EQ(rx.steps.size(), static_cast<std::size_t>(kEpisodes * steps_per_episode));
  EXPECT_EQ(rx.other, 0);
  for (int i = 0; i < kEpisodes; ++i) {
    expect_episode(rx.episodes[static_cast<std::size_t>(i)], i);
    const auto& p = rx.progress[static_cast<std::size_t>(i)];
    EXPECT_EQ(p.version, wdt_lcm::progress_t::VERSION);
    EXPECT_EQ(p.done, i + 1);
    EXPECT_EQ(p.total, kEpisodes);
    EXPECT_DOUBLE_EQ(p.eta_s, 0.5 * (kEpisodes - i - 1));
    EXPECT_GE(p.utime, t0);
    EXPECT_LE(p.utime, t1);
    for (int j = 0; j < steps_per_episode; ++j)
      expect_step(rx.steps[static_cast<std::size_t>(i * steps_per_episode + j)], i, j * kEvery);
  }
}

TEST(TelemetryMemq, StepsOffSendsNoStepMessages) {
  TelemetryPublisher pub("memq://", StepRate{0, 0.0});
  Received rx;
  pub.lcm_handle().lcm.subscribe("WDT_.*", &Received::on_message, &rx);
  publish_run(pub, 3, 10);
  drain(pub.lcm_handle().lcm);
  EXPECT_EQ(rx.steps.size(), 0u);
  EXPECT_EQ(rx.episodes.size(), 3u);
  EXPECT_EQ(pub.counters().steps_skipped, 30u);
  EXPECT_FALSE(pub.publish_step(make_step(0, 0)));
}

TEST(TelemetryMemq, ConcurrentPublishersLoseNothing) {
  constexpr int kThreads = 4, kPerThread = 25, kSteps = 12, kEvery = 3;
  TelemetryPublisher pub("memq://", StepRate{kEvery, 0.0});
  Received rx;
  pub.lcm_handle().lcm.subscribe("WDT_.*", &Received::on_message, &rx);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < kPerThread; ++k) {
        const int i = t * kPerThread + k;
        for (int s = 0; s < kSteps; ++s) pub.publish_step(make_step(i, s));
        pub.publish_episode(make_record(i));
        pub.publish_progress(make_progress(i, kThreads * kPerThread));
      }
    });
  for (auto& th : threads) th.join();
  drain(pub.lcm_handle().lcm);

  constexpr int kEpisodes = kThreads * kPerThread;
  const auto c = pub.counters();
  EXPECT_EQ(c.episodes, kEpisodes);
  EXPECT_EQ(c.steps, kEpisodes * admitted_steps(kSteps, kEvery));
  ASSERT_EQ(rx.episodes.size(), static_cast<std::size_t>(kEpisodes));
  ASSERT_EQ(rx.steps.size(), c.steps);
  ASSERT_EQ(rx.progress.size(), c.progress);
  // Each episode exactly once, intact.
  std::set<int> seeds;
  for (const auto& m : rx.episodes) {
    expect_episode(m, m.key.seed);
    seeds.insert(m.key.seed);
  }
  EXPECT_EQ(seeds.size(), static_cast<std::size_t>(kEpisodes));
  for (const auto& m : rx.steps) {
    EXPECT_EQ(m.step % kEvery, 0);
    expect_step(m, m.key.seed, m.step);
  }
}

// ---- (b) file:// log read back with lcm::LogFile -----------------------------------------------

TEST(TelemetryFileLog, LogReadsBackEveryMessageInOrder) {
  constexpr int kEpisodes = 5, kSteps = 9, kEvery = 2;
  const std::filesystem::path log =
      std::filesystem::path(::testing::TempDir()) /
      ("wdt_telemetry_" + std::to_string(::getpid()) + ".lcmlog");
  std::filesystem::remove(log);
  TelemetryCounters sent;
  {
    TelemetryPublisher pub("file://" + log.string() + "?mode=w", StepRate{kEvery, 0.0});
    publish_run(pub, kEpisodes, kSteps);
    sent = pub.counters();
  }  // closing LCM flushes the log
  ASSERT_TRUE(std::filesystem::exists(log));

  lcm::LogFile file(log.string(), "r");
  ASSERT_TRUE(file.good());
  Received rx;
  std::vector<std::string> order;
  std::int64_t last_event = -1;
  for (const lcm::LogEvent* ev = file.readNextEvent(); ev != nullptr; ev = file.readNextEvent()) {
    EXPECT_EQ(ev->eventnum, last_event + 1);
    last_event = ev->eventnum;
    rx.add(ev->channel, ev->data, ev->datalen);
    order.push_back(ev->channel);
  }
  const int per_episode = admitted_steps(kSteps, kEvery);  // 0, 2, 4, 6, 8
  ASSERT_EQ(per_episode, 5);
  EXPECT_EQ(sent.steps, kEpisodes * per_episode);
  ASSERT_EQ(rx.episodes.size(), static_cast<std::size_t>(kEpisodes));
  ASSERT_EQ(rx.progress.size(), static_cast<std::size_t>(kEpisodes));
  ASSERT_EQ(rx.steps.size(), sent.steps);
  EXPECT_EQ(order.size(), sent.sent());
  // Per episode: its steps, then the episode, then progress.
  ASSERT_GE(order.size(), 7u);
  for (int j = 0; j < per_episode; ++j) EXPECT_EQ(order[static_cast<std::size_t>(j)], "WDT_STEP");
  EXPECT_EQ(order[5], "WDT_EPISODE");
  EXPECT_EQ(order[6], "WDT_PROGRESS");
  for (int i = 0; i < kEpisodes; ++i) {
    expect_episode(rx.episodes[static_cast<std::size_t>(i)], i);
    EXPECT_EQ(rx.progress[static_cast<std::size_t>(i)].done, i + 1);
  }
  std::filesystem::remove(log);
}

TEST(TelemetryFileLog, UnwritableLogThrows) {
  EXPECT_THROW(TelemetryPublisher("file:///nonexistent-dir/x/y.lcmlog?mode=w"), Error);
}

// ---- wdt_lcm_echo's lines ----------------------------------------------------------------------

TEST(TelemetryFormat, OneLinePerMessage) {
  const auto enc = [](const auto& msg) {
    std::vector<unsigned char> buf(static_cast<std::size_t>(msg.getEncodedSize()));
    msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
    return buf;
  };
  const auto ep = enc(detail::to_lcm(make_record(2), 0));
  const std::string line =
      detail::format_telemetry_line("WDT_EPISODE", ep.data(), static_cast<int>(ep.size()));
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_NE(line.find("WDT_EPISODE m2 P3 seed 2"), std::string::npos) << line;
  EXPECT_NE(line.find("actions=12 fewest=8 npl=1.500 spl=0.667"), std::string::npos) << line;

  const auto st = enc(detail::to_lcm(make_step(1, 4), 0));
  const std::string sline =
      detail::format_telemetry_line("WDT_STEP", st.data(), static_cast<int>(st.size()));
  EXPECT_NE(sline.find("step=4 action=L true=(1.000,2.000,0.040)"), std::string::npos) << sline;

  // Doubles survive the decode (LCM 1.3 decodes them through an int64_t* cast, which GCC may
  // optimise away under strict aliasing).
  const auto pr = enc(detail::to_lcm(make_progress(3, 10), 0));
  EXPECT_EQ(detail::format_telemetry_line("WDT_PROGRESS", pr.data(), static_cast<int>(pr.size())),
            "WDT_PROGRESS done=4 total=10 elapsed_s=2.000 rate_per_s=2.000 eta_s=3.000");

  // Wrong type for the channel, unknown channel: no line.
  EXPECT_EQ(detail::format_telemetry_line("WDT_PROGRESS", st.data(), static_cast<int>(st.size())), "");
  EXPECT_EQ(detail::format_telemetry_line("OTHER", st.data(), static_cast<int>(st.size())), "");
}

TEST(TelemetryConvert, EmptyPathsAndZeroFewest) {
  EpisodeRecord r;
  r.success = true;
  const auto m = detail::to_lcm(r, 7);
  EXPECT_EQ(m.utime, 7);
  EXPECT_EQ(m.n_poses, 0);
  EXPECT_DOUBLE_EQ(m.true_path_length_m, 0.0);
  EXPECT_DOUBLE_EQ(m.final_drift_m, 0.0);
  EXPECT_TRUE(std::isnan(m.npl));
  EXPECT_DOUBLE_EQ(m.spl, 1.0);  // success without moving
}

}  // namespace
}  // namespace wdt
