// wdt_bench: evaluates every navigator on the test maps and prints the paper's tables.
//   wdt_bench --maps P..U --seeds 20
// Writes table1.md, table2.md, table4.md, table5.md, results.json, episodes.csv, fig5.png and one trajectory
// picture per task into --out, replaced as one set. Ctrl-C or SIGTERM stops after the running
// episodes and keeps what finished (exit 130 or 143).
//   wdt_bench --explain wan:P:7:0 --out out/
// runs that one episode and writes it step by step (explain.csv, explain.png) with its reports.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "wdt/core/cli.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/log.hpp"
#include "wdt/core/output_dir.hpp"
#include "wdt/eval/explain.hpp"
#include "wdt/eval/map_list.hpp"
#include "wdt/eval/metrics.hpp"
#include "wdt/eval/report.hpp"
#include "wdt/eval/runner.hpp"
#ifdef WDT_HAVE_TELEMETRY
#include "wdt/telemetry/publisher.hpp"
#endif

namespace {
// SIGINT (Ctrl-C) and SIGTERM (timeout, CI cancellation, container stop) both stop the run after
// the running episodes; the exit status is 128 + the signal (130, 143), as shells report it.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void on_stop_signal(int sig) {
  if (g_stop.exchange(true)) std::_Exit(128 + sig);  // a second signal leaves at once
  g_signal.store(sig);
}
void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

std::vector<std::string> split_csv(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"wdt_bench: the paper's tables for every navigator on the WDT floor plans"};
  std::vector<std::string> maps;
  std::string targets = "all", methods, out = "results/latest";
  wdt::BenchConfig cfg;
  std::string maps_dir = "maps", models_dir = "models", cache_dir = ".cache/wdt";
  int threads = 0;
  double act_fwd = cfg.sim.actuation.forward, act_lat = cfg.sim.actuation.lateral,
         act_head_deg = wdt::rad2deg(cfg.sim.actuation.heading);
  double snr_noise = cfg.sim.wireless.snr_db;
  bool no_noise = false, no_pictures = false, quiet = false;
  std::string lcm_url, explain;
  bool no_lcm = false;
  int lcm_step_every = 10;
  wdt::BoundedOptions bounded;
  app.add_option("--maps", maps,
                 "maps: P..U, A,C,F, train, test, all, or .yaml paths (repeat --maps, or quote a path with "
                 "commas: '\"my maps/a,b.yaml\"') [P..U]")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--targets", targets, "targets: all, 1..3, 1,4,7")->capture_default_str();
  bounded.add(app, "--seeds", cfg.seeds, 1, static_cast<int>(wdt::kMaxSeeds), "repeats per task");
  app.add_option("--methods", methods,
                 "comma-separated navigators, .wdtm paths, or NAME=PATTERN for one method with several models "
                 "(training seeds), e.g. pirl=models/pirl/seed*.wdtm (default: "
                 "oracle,wan,vslam,pirl,nprl,pirl_no_snr,pirl_no_ls)");
  bounded.add(app, "--threads", threads, 0, static_cast<int>(wdt::kMaxThreads),
              "worker threads (0 = all cores)");
  app.add_option("--out", out, "output folder")->capture_default_str();
  bounded.add(app, "--horizon", cfg.sim.horizon, 1, static_cast<int>(wdt::kMaxHorizon),
              "primitive actions per episode");
  app.add_option("--maps-dir", maps_dir, "folder of the map files")->capture_default_str();
  app.add_option("--models-dir", models_dir, "folder of the .wdtm models")->capture_default_str();
  app.add_option("--cache-dir", cache_dir, "cache of wireless fields and fewest-actions results")->capture_default_str();
  bounded.add(app, "--actuation-forward", act_fwd, 0.0, 1.0, "actuation noise, forward std (m)");
  bounded.add(app, "--actuation-lateral", act_lat, 0.0, 1.0, "actuation noise, lateral std (m)");
  bounded.add(app, "--actuation-heading", act_head_deg, 0.0, 180.0, "actuation noise, heading std (deg)");
  bounded.add(app, "--wireless-snr-noise", snr_noise, 0.0, 100.0, "wireless SNR noise std (dB)");
  app.add_flag("--no-noise", no_noise, "all actuation, odometry and measurement noise off");
  app.add_option("--explain", explain,
                 "run one episode METHOD:MAP:TARGET:SEED (e.g. wan:P:7:0) and write it step by step to "
                 "--out (explain.csv, explain.png)");
  app.add_flag("--no-pictures", no_pictures, "skip the per-task trajectory pictures");
  app.add_flag("--quiet", quiet, "no progress line");
  app.add_option("--lcm", lcm_url, "LCM URL for telemetry (default: $LCM_DEFAULT_URL or udpm://239.255.76.67:7667?ttl=0)");
  app.add_flag("--no-lcm", no_lcm, "no telemetry");
  bounded.add(app, "--lcm-step-every", lcm_step_every, 0, 1000000,
              "publish every Nth step of each episode (0: no steps)");
  if (const auto rc = wdt::parse_command_line(app, "wdt_bench", argc, argv)) return *rc;
  return wdt::run_tool("wdt_bench", [&] {
    bounded.check();
    cfg.maps = wdt::parse_map_args(maps.empty() ? std::vector<std::string>{"P..U"} : maps);
    cfg.targets = wdt::parse_target_list(targets);
    cfg.threads = static_cast<std::size_t>(threads);
    cfg.maps_dir = maps_dir;
    cfg.models_dir = models_dir;
    cfg.cache_dir = cache_dir;
    cfg.progress = !quiet;
    cfg.sim.actuation.forward = act_fwd;
    cfg.sim.actuation.lateral = act_lat;
    cfg.sim.actuation.heading = wdt::deg2rad(act_head_deg);
    cfg.sim.wireless.snr_db = snr_noise;
    if (no_noise) {
      cfg.sim.actuation = {0, 0, 0};
      cfg.sim.odometry = {0, 0, 0};
      cfg.sim.wireless = {0, 0, 0};
    }
    if (app.count("--explain") > 0) {
      if (app.count("--methods") > 0) throw wdt::Error("", "--explain", "names its own method; drop --methods");
      const wdt::ExplainRequest request = wdt::parse_explain(explain);
      wdt::StagedOutputDir out_dir(out, "results.json");
      const wdt::ExplainResult e = wdt::explain_episode(cfg, request);
      wdt::write_file_atomic(out_dir.staging() / "explain.csv", wdt::explain_csv(e));
      wdt::write_explain_png(out_dir.staging() / "explain.png", e);
      wdt::ReportInput in;
      in.records = e.run.records;
      in.methods = e.run.methods;
      in.maps = e.run.maps;
      in.seeds = 1;
      in.command = "wdt_bench --explain " + explain;
      wdt::write_reports(out_dir.staging(), in);
      out_dir.commit();
      const wdt::EpisodeRecord& r = e.record();
      std::fprintf(stderr, "wdt_bench: %s %s target %d seed %d: %s after %d actions (fewest %d); %s/explain.csv\n",
                   r.key.method.c_str(), r.key.map.c_str(), r.key.target_id, r.key.seed,
                   r.success ? "success" : "failure", r.actions, r.fewest_actions, out.c_str());
      return 0;
    }
    const bool named = app.count("--methods") > 0;
    if (named && split_csv(methods).empty()) throw wdt::Error("", "--methods", "no methods given");
    const std::vector<std::string> names = named ? split_csv(methods) : wdt::default_methods();
    const auto request = named ? wdt::MethodRequest::kNamed : wdt::MethodRequest::kDefault;
    for (const auto& n : names) {
      cfg.methods.push_back(wdt::resolve_method(n, cfg.models_dir, request));
      // Records are keyed by the method's name: two columns of one name would be merged.
      for (std::size_t k = 0; k + 1 < cfg.methods.size(); ++k)
        if (cfg.methods[k].name == cfg.methods.back().name)
          throw wdt::Error(
              "", "--methods",
              "two methods named '" + cfg.methods.back().name + "' (" + names[k] + ", " + n + ")");
      if (!cfg.methods.back().factory)
        wdt::log_warn("method " + n + " shows as missing: " + cfg.methods.back().missing_reason);
    }
    // Before any work: the output folder must be writable and not in use by another run.
    wdt::StagedOutputDir out_dir(out, "results.json");

#ifdef WDT_HAVE_TELEMETRY
    std::unique_ptr<wdt::TelemetryPublisher> telemetry;
    if (!no_lcm) {
      try {
        telemetry = std::make_unique<wdt::TelemetryPublisher>(lcm_url, wdt::StepRate{lcm_step_every, 0.0});
      } catch (const wdt::Error& e) {
        wdt::log_warn(std::string("telemetry off: ") + e.what());
      }
    }
    if (telemetry) {
      wdt::TelemetryPublisher* t = telemetry.get();
      cfg.on_episode = [t](const wdt::EpisodeRecord& r) { t->publish_episode(r); };
      cfg.on_progress = [t](const wdt::RunProgress& p) { t->publish_progress(p); };
      if (lcm_step_every > 0) cfg.on_step = [t](const wdt::StepState& s) { t->publish_step(s); };
    }
#else
    (void)no_lcm;
    (void)lcm_step_every;
#endif
    install_stop_handlers();
    cfg.stop = &g_stop;
    const wdt::BenchResult result = wdt::run_benchmark(cfg);

    std::string command;
    for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(i == 0 ? "wdt_bench" : argv[i]);
    wdt::ReportInput in;
    in.records = result.records;
    in.methods = result.methods;
    in.missing = result.missing;
    in.maps = result.maps;
    in.seeds = cfg.seeds;
    in.command = command;
    in.interrupted = result.interrupted;
    // The tables go to the terminal first, so a failure to write the files loses nothing.
    const auto metrics = wdt::compute_metrics(in.records);
    std::cout << "\n"
              << wdt::table1_markdown(in, metrics) << "\n"
              << wdt::table2_markdown(in, metrics) << std::flush;
    wdt::write_reports(out_dir.staging(), in);
    if (!no_pictures && !result.interrupted) wdt::write_trajectory_pictures(out_dir.staging(), result);
    out_dir.commit();
    std::fprintf(stderr,
                 "wdt_bench: %zu episodes in %.1f s (+ %.1f s preparing: %d fields traced, %d from cache), %.1f episodes/s; "
                 "reports in %s\n",
                 result.records.size(), result.run_seconds, result.prepare_seconds, result.fields_traced,
                 result.fields_cached, result.run_seconds > 0 ? static_cast<double>(result.records.size()) / result.run_seconds : 0.0,
                 out.c_str());
    if (!result.interrupted) return 0;
    return g_signal.load() == SIGTERM ? 128 + SIGTERM : 128 + SIGINT;
  });
}
