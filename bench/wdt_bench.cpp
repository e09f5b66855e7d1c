// wdt_bench: evaluates every navigator on the test maps and prints the paper's tables.
//   wdt_bench --maps P..U --seeds 20
// Writes table1.md, table2.md, table4.md, table5.md, results.json, episodes.csv, fig5.png and one trajectory
// picture per task into --out, replaced as one set. Ctrl-C or SIGTERM stops after the running
// episodes and keeps what finished (exit 130 or 143).
//   wdt_bench --explain wan:P:7:0 --out out/
// runs that one episode and writes it step by step (explain.csv, explain.png) with its reports.
//   wdt_bench --maps gen:20 --seeds 5
// runs 20 freshly generated test floors (wdt/floorgen/generated_floors.hpp).
//   wdt_bench ... --shard 2/4 --out part2    then    wdt_bench merge part1 part2 part3 part4 --out OUT
// runs one of 4 disjoint parts of the episode list, and builds the reports of the whole run from
// the parts (byte-identical to the single run; wdt/eval/shards.hpp).
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <sstream>

#include "wdt/core/cli.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/log.hpp"
#include "wdt/core/output_dir.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/eval/explain.hpp"
#include "wdt/eval/map_list.hpp"
#include "wdt/eval/metrics.hpp"
#include "wdt/eval/report.hpp"
#include "wdt/eval/runner.hpp"
#include "wdt/eval/shards.hpp"
#include "wdt/floorgen/generated_floors.hpp"
#include "wdt/nn/kernels.hpp"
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

/// Every option of a run. Not movable: the bounded options refer to its members.
struct BenchOptions {
  std::vector<std::string> maps;
  std::string targets = "all", methods, out = "results/latest", shard, write_maps;
  wdt::BenchConfig cfg;
  std::string maps_dir = "maps", models_dir = "models", cache_dir = ".cache/wdt";
  int threads = 0;
  double act_fwd = cfg.sim.actuation.forward, act_lat = cfg.sim.actuation.lateral,
         act_head_deg = wdt::rad2deg(cfg.sim.actuation.heading);
  double snr_noise = cfg.sim.wireless.snr_db;
  double detour_ratio = cfg.sim.subgoal_detour_ratio;
  bool no_noise = false, no_pictures = false, quiet = false, dead_reckoning = false, no_lax_retry = false;
  std::string lcm_url, explain;
  bool no_lcm = false;
  int lcm_step_every = 10;
  wdt::BoundedOptions bounded;
  std::vector<wdt::GeneratedFloor> floors;  ///< the floors of gen:N entries, once configured
};

// Options that say where the results go, not what they are: left out of the command the reports
// show, so a sharded run and its merge report the command of the single run.
bool is_placement_option(const std::string& name) {
  return name == "--shard" || name == "--out" || name == "--write-maps";
}

/// The run's arguments (after the tool name) without the placement options and their values.
std::vector<std::string> result_arguments(int argc, char** argv) {
  std::vector<std::string> out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    if (is_placement_option(a.substr(0, eq))) {
      if (eq == std::string::npos) ++i;  // "--out DIR": skip the value too
      continue;
    }
    out.push_back(a);
  }
  return out;
}

std::string command_text(const std::vector<std::string>& arguments) {
  std::string command = "wdt_bench";
  for (const std::string& a : arguments) command += " " + a;
  return command;
}

void add_options(CLI::App& app, BenchOptions& o) {
  app.add_option("--maps", o.maps,
                 "maps: P..U, A,C,F, train, test, all, gen:N[:SEED] (N fresh test floors), or .yaml paths "
                 "(repeat --maps, or quote a path with commas: '\"my maps/a,b.yaml\"') [P..U]")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--targets", o.targets, "targets: all, 1..3, 1,4,7")->capture_default_str();
  o.bounded.add(app, "--seeds", o.cfg.seeds, 1, static_cast<int>(wdt::kMaxSeeds), "repeats per task");
  app.add_option("--methods", o.methods,
                 "comma-separated navigators, .wdtm paths, or NAME=PATTERN for one method with several models "
                 "(training seeds), e.g. pirl=models/pirl/seed*.wdtm (default: "
                 "oracle,wan,vslam,pirl,nprl,pirl_no_snr,pirl_no_ls)");
  o.bounded.add(app, "--threads", o.threads, 0, static_cast<int>(wdt::kMaxThreads),
                "worker threads (0 = all cores)");
  app.add_option("--out", o.out, "output folder")->capture_default_str();
  o.bounded.add(app, "--horizon", o.cfg.sim.horizon, 1, static_cast<int>(wdt::kMaxHorizon),
                "primitive actions per episode");
  app.add_option("--maps-dir", o.maps_dir, "folder of the map files")->capture_default_str();
  app.add_option("--models-dir", o.models_dir, "folder of the .wdtm models")->capture_default_str();
  app.add_option("--cache-dir", o.cache_dir,
                 "cache of wireless fields, fewest-actions results and generated floors")
      ->capture_default_str();
  o.bounded.add(app, "--actuation-forward", o.act_fwd, 0.0, 1.0, "actuation noise, forward std (m)");
  o.bounded.add(app, "--actuation-lateral", o.act_lat, 0.0, 1.0, "actuation noise, lateral std (m)");
  o.bounded.add(app, "--actuation-heading", o.act_head_deg, 0.0, 180.0, "actuation noise, heading std (deg)");
  o.bounded.add(app, "--wireless-snr-noise", o.snr_noise, 0.0, 100.0, "wireless SNR noise std (dB)");
  o.bounded.add(app, "--subgoal-detour-ratio", o.detour_ratio, 0.0, 100.0,
                "decision step: walk round an obstacle on the heading's line when the way is at most this many "
                "subgoal distances (0: off; the learned models' executor, docs/simulator.md)");
  app.add_flag("--no-lax-retry", o.no_lax_retry,
               "decision step: a heading the planner's inflation blocks stays blocked (SimConfig::subgoal_lax_retry "
               "off; docs/simulator.md)");
  app.add_flag("--dead-reckoning", o.dead_reckoning,
               "the learned navigators' pose estimate from odometry alone, without the simulator's scan "
               "matching (SimConfig::localize; WAN and V-SLAM localize themselves either way)");
  app.add_flag("--no-noise", o.no_noise, "all actuation, odometry and measurement noise off");
  app.add_option("--explain", o.explain,
                 "run one episode METHOD:MAP:TARGET:SEED (e.g. wan:P:7:0) and write it step by step to "
                 "--out (explain.csv, explain.png)");
  app.add_option("--shard", o.shard,
                 "run the K-th of N disjoint parts of the episode list and write its records to --out "
                 "(K/N; build the reports with: wdt_bench merge DIR... --out OUT)");
  app.add_option("--write-maps", o.write_maps, "write the generated floors (gen:N) into this folder");
  app.add_flag("--no-pictures", o.no_pictures, "skip the per-task trajectory pictures");
  app.add_flag("--quiet", o.quiet, "no progress line");
  app.add_option("--lcm", o.lcm_url,
                 "LCM URL for telemetry (default: $LCM_DEFAULT_URL or udpm://239.255.76.67:7667?ttl=0)");
  app.add_flag("--no-lcm", o.no_lcm, "no telemetry");
  o.bounded.add(app, "--lcm-step-every", o.lcm_step_every, 0, 1000000,
                "publish every Nth step of each episode (0: no steps)");
}

/// Fills o.cfg from the parsed options (except the methods), generating the floors of gen:N entries.
void configure(BenchOptions& o) {
  o.bounded.check();
  wdt::BenchConfig& cfg = o.cfg;
  cfg.targets = wdt::parse_target_list(o.targets);
  cfg.threads = static_cast<std::size_t>(o.threads);
  cfg.maps_dir = o.maps_dir;
  cfg.models_dir = o.models_dir;
  cfg.cache_dir = o.cache_dir;
  cfg.progress = !o.quiet;
  cfg.sim.actuation.forward = o.act_fwd;
  cfg.sim.actuation.lateral = o.act_lat;
  cfg.sim.actuation.heading = wdt::deg2rad(o.act_head_deg);
  cfg.sim.wireless.snr_db = o.snr_noise;
  cfg.sim.subgoal_detour_ratio = o.detour_ratio;
  cfg.sim.localize = !o.dead_reckoning;
  cfg.sim.subgoal_lax_retry = !o.no_lax_retry;
  if (o.no_noise) {
    cfg.sim.actuation = {0, 0, 0};
    cfg.sim.odometry = {0, 0, 0};
    cfg.sim.wireless = {0, 0, 0};
  }
  if (!o.shard.empty()) cfg.shard = wdt::parse_shard(o.shard);
  const std::vector<std::string> entries =
      wdt::parse_map_args(o.maps.empty() ? std::vector<std::string>{"P..U"} : o.maps);
  wdt::ThreadPool pool(cfg.threads);
  cfg.maps = wdt::expand_generated_maps(entries, cfg.cache_dir / "floors", cfg.tracer, pool, cfg.progress,
                                        &o.floors);
  if (!o.write_maps.empty()) {
    if (o.floors.empty())
      throw wdt::Error("", "--write-maps", "no generated floors to write (use --maps gen:N)");
    for (const wdt::GeneratedFloor& f : o.floors) wdt::write_generated_floor(f, o.write_maps);
  }
}

void resolve_methods(const CLI::App& app, BenchOptions& o) {
  const bool named = app.count("--methods") > 0;
  if (named && split_csv(o.methods).empty()) throw wdt::Error("", "--methods", "no methods given");
  const std::vector<std::string> names = named ? split_csv(o.methods) : wdt::default_methods();
  const auto request = named ? wdt::MethodRequest::kNamed : wdt::MethodRequest::kDefault;
  std::vector<wdt::MethodSpec>& methods = o.cfg.methods;
  for (const auto& n : names) {
    methods.push_back(wdt::resolve_method(n, o.cfg.models_dir, request));
    // Records are keyed by the method's name: two columns of one name would be merged.
    for (std::size_t k = 0; k + 1 < methods.size(); ++k)
      if (methods[k].name == methods.back().name)
        throw wdt::Error("", "--methods",
                         "two methods named '" + methods.back().name + "' (" + names[k] + ", " + n + ")");
    if (!methods.back().factory)
      wdt::log_warn("method " + n + " shows as missing: " + methods.back().missing_reason);
  }
}

/// Prints Tables I and II and writes every report of a whole run into out_dir, then commits it.
void write_run_reports(const wdt::BenchResult& result, const BenchOptions& o, const std::string& command,
                       wdt::StagedOutputDir& out_dir) {
  wdt::ReportInput in;
  in.records = result.records;
  in.methods = result.methods;
  in.missing = result.missing;
  in.maps = result.maps;
  in.seeds = o.cfg.seeds;
  in.command = command;
  in.interrupted = result.interrupted;
  // The tables go to the terminal first, so a failure to write the files loses nothing.
  const auto metrics = wdt::compute_metrics(in.records);
  std::cout << "\n"
            << wdt::table1_markdown(in, metrics) << "\n"
            << wdt::table2_markdown(in, metrics) << std::flush;
  wdt::write_reports(out_dir.staging(), in);
  if (!o.no_pictures && !result.interrupted) wdt::write_trajectory_pictures(out_dir.staging(), result);
  out_dir.commit();
}

int explain_one(const CLI::App& app, BenchOptions& o) {
  if (app.count("--methods") > 0) throw wdt::Error("", "--explain", "names its own method; drop --methods");
  if (!o.shard.empty()) throw wdt::Error("", "--explain", "runs one episode; drop --shard");
  const wdt::ExplainRequest request = wdt::parse_explain(o.explain);
  wdt::StagedOutputDir out_dir(o.out, "results.json");
  const wdt::ExplainResult e = wdt::explain_episode(o.cfg, request);
  wdt::write_file_atomic(out_dir.staging() / "explain.csv", wdt::explain_csv(e));
  wdt::write_explain_png(out_dir.staging() / "explain.png", e);
  wdt::ReportInput in;
  in.records = e.run.records;
  in.methods = e.run.methods;
  in.maps = e.run.maps;
  in.seeds = 1;
  in.command = "wdt_bench --explain " + o.explain;
  wdt::write_reports(out_dir.staging(), in);
  out_dir.commit();
  const wdt::EpisodeRecord& r = e.record();
  std::fprintf(stderr,
               "wdt_bench: %s %s target %d seed %d: %s after %d actions (fewest %d); %s/explain.csv\n",
               r.key.method.c_str(), r.key.map.c_str(), r.key.target_id, r.key.seed,
               r.success ? "success" : "failure", r.actions, r.fewest_actions, o.out.c_str());
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{
      "wdt_bench: the paper's tables for every navigator on the WDT floor plans\n"
      "  (wdt_bench merge DIR... --out OUT: the reports of a run from its --shard parts)"};
  BenchOptions o;
  add_options(app, o);
  if (const auto rc = wdt::parse_command_line(app, "wdt_bench", argc, argv)) return *rc;
  return wdt::run_tool("wdt_bench", [&] {
    configure(o);
    // The learned models' kernels at the x86-64-v2 baseline unless WDT_NN_ISA asks for another
    // level, so that the records are the same on every machine (docs/wdtm_format.md "Kernels by
    // ISA"); a bad WDT_NN_ISA is refused here, before any work.
    wdt::set_default_nn_isa("v2");
    wdt::default_nn_kernels();
    if (app.count("--explain") > 0) return explain_one(app, o);
    resolve_methods(app, o);
    const bool sharded = !o.shard.empty();
    // Before any work: the output folder must be writable and not in use by another run.
    wdt::StagedOutputDir out_dir(o.out, sharded ? wdt::kShardRecordsFile : "results.json");
    wdt::BenchConfig& cfg = o.cfg;
#ifdef WDT_HAVE_TELEMETRY
    std::unique_ptr<wdt::TelemetryPublisher> telemetry;
    if (!o.no_lcm) {
      try {
        telemetry =
            std::make_unique<wdt::TelemetryPublisher>(o.lcm_url, wdt::StepRate{o.lcm_step_every, 0.0});
      } catch (const wdt::Error& e) {
        wdt::log_warn(std::string("telemetry off: ") + e.what());
      }
    }
    if (telemetry) {
      wdt::TelemetryPublisher* t = telemetry.get();
      cfg.on_episode = [t](const wdt::EpisodeRecord& r) { t->publish_episode(r); };
      cfg.on_progress = [t](const wdt::RunProgress& p) { t->publish_progress(p); };
      if (o.lcm_step_every > 0) cfg.on_step = [t](const wdt::StepState& s) { t->publish_step(s); };
    }
#endif
    install_stop_handlers();
    cfg.stop = &g_stop;
    const wdt::BenchResult result = wdt::run_benchmark(cfg);
    const std::vector<std::string> arguments = result_arguments(argc, argv);
    if (sharded) {
      wdt::ShardRecords part;
      part.arguments = arguments;
      part.shard = cfg.shard;
      part.planned = result.planned_episodes;
      part.indices = result.episode_indices;
      part.records = result.records;
      part.interrupted = result.interrupted;
      wdt::write_shard_records(out_dir.staging() / wdt::kShardRecordsFile, part);
      out_dir.commit();
    } else {
      write_run_reports(result, o, command_text(arguments), out_dir);
    }
    std::fprintf(
        stderr,
        "wdt_bench: %s%zu episodes in %.1f s (+ %.1f s preparing: %d fields traced, %d from cache), %.1f "
        "episodes/s; %s in %s\n",
        sharded ? ("shard " + o.shard + ": ").c_str() : "", result.records.size(), result.run_seconds,
        result.prepare_seconds, result.fields_traced, result.fields_cached,
        result.run_seconds > 0 ? static_cast<double>(result.records.size()) / result.run_seconds : 0.0,
        sharded ? "records" : "reports", o.out.c_str());
    if (!result.interrupted) return 0;
    return g_signal.load() == SIGTERM ? 128 + SIGTERM : 128 + SIGINT;
  });
}

/// wdt_bench merge DIR... --out OUT: the run's configuration comes from the command the parts
/// recorded (maps, fields and fewest actions prepared as the run did, from the cache), its
/// records from the parts.
int merge(int argc, char** argv) {
  CLI::App app{"wdt_bench merge: the reports of a run from the records of its --shard K/N parts"};
  std::vector<std::string> dirs;
  std::string out = "results/latest";
  bool quiet = false;
  app.add_option("dirs", dirs, "the --out folders of the parts (every K of K/N once)")->required();
  app.add_option("--out", out, "output folder for the reports")->capture_default_str();
  app.add_flag("--quiet", quiet, "no progress line");
  if (const auto rc = wdt::parse_command_line(app, "wdt_bench merge", argc, argv)) return *rc;
  return wdt::run_tool("wdt_bench", [&] {
    std::vector<wdt::ShardRecords> parts;
    std::vector<std::filesystem::path> files;
    for (const std::string& d : dirs) {
      files.push_back(std::filesystem::path(d) / wdt::kShardRecordsFile);
      parts.push_back(wdt::read_shard_records(files.back()));
    }
    const std::vector<std::string> arguments = parts.front().arguments;
    bool interrupted = false;
    std::vector<wdt::EpisodeRecord> records = wdt::merge_shard_records(std::move(parts), files, &interrupted);
    wdt::StagedOutputDir out_dir(out, "results.json");
    // The run's own command line, parsed as the run parsed it.
    CLI::App run_app{"wdt_bench"};
    BenchOptions o;
    add_options(run_app, o);
    std::vector<std::string> args = {"wdt_bench"};
    args.insert(args.end(), arguments.begin(), arguments.end());
    std::vector<char*> run_argv;
    for (std::string& a : args) run_argv.push_back(a.data());
    try {
      run_app.parse(static_cast<int>(run_argv.size()), run_argv.data());
    } catch (const CLI::ParseError& e) {
      throw wdt::Error(files.front().string(), "", std::string("its command does not parse: ") + e.what());
    }
    configure(o);
    if (quiet) o.cfg.progress = false;
    resolve_methods(run_app, o);
    o.cfg.prepare_only = true;
    wdt::BenchResult result = wdt::run_benchmark(o.cfg);
    result.records = std::move(records);
    result.interrupted = interrupted;
    write_run_reports(result, o, command_text(arguments), out_dir);
    std::fprintf(stderr, "wdt_bench: %zu episodes merged from %zu shards; reports in %s\n",
                 result.records.size(), dirs.size(), out.c_str());
    return 0;
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "merge") == 0) return merge(argc - 1, argv + 1);
  return run(argc, argv);
}
