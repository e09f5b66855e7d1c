// wdt_trace: trace the wireless field of a map for one or all targets, print its statistics and
// write PNG views (SNR heat map, link state, AoA arrows) like the paper's Fig. 2.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "wdt/core/cli.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/progress.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/eval/map_list.hpp"
#include "wdt/rf/field_builder.hpp"
#include "wdt/rf/field_images.hpp"

namespace fs = std::filesystem;

namespace {

std::string pct(std::size_t part, std::size_t whole) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0);
  return b;
}
std::string num(double v, const char* fmt = "%.1f") {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}
std::string stats_row(const std::string& label, const wdt::FieldStats& st, int fields) {
  return "| " + label + " | " + std::to_string(fields) + " | " + std::to_string(st.cells) + " | " +
         pct(st.los, st.cells) + " | " + pct(st.nlos1, st.cells) + " | " + pct(st.nlos2, st.cells) + " | " +
         pct(st.outage, st.cells) + " | " + num(st.mean_drop_nlos1_to_nlos2_db) + " | " +
         num(100.0 * st.adjacent_within_3db) + " | " + num(st.mean_detected_paths, "%.2f") + " |\n";
}

/// --stats: one row per map (its targets' fields pooled), pooled rows for the train and test
/// splits, and the predecessor's demo map for reference; printed and optionally written (--table).
int run_stats(const std::string& list, const std::string& maps_dir, const wdt::TracerConfig& cfg,
              const fs::path& cache_dir, wdt::ThreadPool& pool, const std::string& table) {
  const std::vector<std::string> names = wdt::parse_map_list(list);
  std::string out =
      "| Map | fields | cells | LOS % | 1-NLOS % | 2+-NLOS % | outage % | drop 1-NLOS -> 2+-NLOS (dB) | "
      "adjacent LOS/1-NLOS within 3 dB (%) | detected paths per cell |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::vector<wdt::FieldStats> train, test, all;
  for (const std::string& name : names) {
    const fs::path file = wdt::resolve_map(name, maps_dir);
    const wdt::FloorPlan plan = wdt::load_floor_plan(file, wdt::LoadOptions{false});
    if (plan.spec.targets.empty()) throw wdt::Error(file.string(), "targets", "the map has no targets");
    std::vector<wdt::FieldStats> parts;
    wdt::Progress progress("stats " + plan.spec.name, plan.spec.targets.size(), "fields");
    for (const wdt::Target& t : plan.spec.targets) {
      const wdt::WirelessField field = wdt::load_or_trace_field(plan, t.position, cfg, cache_dir, pool);
      parts.push_back(wdt::field_stats(field));
      progress.tick();
    }
    progress.finish();
    const wdt::FieldStats st = wdt::pool_field_stats(parts);
    out += stats_row(plan.spec.name, st, static_cast<int>(parts.size()));
    (plan.spec.split == "train" ? train : plan.spec.split == "test" ? test : all).push_back(st);
    std::fflush(stdout);
  }
  auto fields_of = [](const std::vector<wdt::FieldStats>& v, int per) { return static_cast<int>(v.size()) * per; };
  if (!train.empty()) out += stats_row("**train (pooled)**", wdt::pool_field_stats(train), fields_of(train, 10));
  if (!test.empty()) out += stats_row("**test (pooled)**", wdt::pool_field_stats(test), fields_of(test, 10));
  out += "| predecessor's demo map (reference) | 1 | 5071 | 65 | 23 | 7 | 5 | - | - | - |\n";
  std::fputs(out.c_str(), stdout);
  if (!table.empty()) {
    wdt::write_file_atomic(table, out);
    std::printf("wrote %s\n", table.c_str());
  }
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"Trace the wireless field of a map (docs/physics.md) and write PNG views."};
  std::string map;
  std::string maps_dir = "maps";
  int target = 1;
  bool all = false;
  std::string out = "trace_out";
  std::string cache;
  int threads = 0;
  wdt::TracerConfig cfg;
  bool no_diffraction = false;
  bool no_transmission = false;
  bool stats = false;
  std::string table;
  wdt::BoundedOptions bounded;
  app.add_option("map", map, "map name (A..U) or path to a map .yaml; with --stats a list (A..U, P,Q, test)")
      ->required();
  app.add_flag("--stats", stats, "statistics table: one row per map over all its targets' fields");
  app.add_option("--table", table, "with --stats: also write the markdown table to this file");
  app.add_option("--maps-dir", maps_dir, "folder of map files")->capture_default_str();
  bounded.add(app, "--target", target, 1, 10000, "target id (default 1)");
  app.add_flag("--all", all, "trace every target of the map");
  app.add_option("--out", out, "output folder for PNGs")->capture_default_str();
  app.add_option("--cache", cache, "field cache folder (default: <out>/cache; 'none' disables)");
  bounded.add(app, "--threads", threads, 0, static_cast<int>(wdt::kMaxThreads),
              "worker threads (0 = all cores)");
  bounded.add(app, "--depth", cfg.max_depth, 0, wdt::kMaxTraceDepth, "maximum reflections per path");
  bounded.add(app, "--rays", cfg.rays, 16, 100000000, "SBR rays from the Tx");
  app.add_flag("--no-diffraction", no_diffraction, "leave out wedge diffraction");
  app.add_flag("--no-transmission", no_transmission, "leave out transmission through walls");
  bounded.add(app, "--max-transmissions", cfg.max_transmissions, 0, wdt::kMaxTraceDepth,
              "maximum wall penetrations per path");
  if (const auto rc = wdt::parse_command_line(app, "wdt_trace", argc, argv)) return *rc;
  bounded.check();
  if (out.empty()) throw wdt::Error("", "--out", "must not be empty (give a folder)");
  cfg.diffraction = !no_diffraction;
  cfg.transmission = !no_transmission;
  cfg.validate();
  const bool target_given = app.count("--target") > 0;
  if (all && target_given) throw wdt::Error("--target and --all exclude each other");
  if (stats) {
    if (target_given || all) throw wdt::Error("", "--stats", "covers every target; drop --target / --all");
    const fs::path stats_cache = cache == "none" ? fs::path() : cache.empty() ? fs::path(".cache/wdt/fields") : fs::path(cache);
    wdt::ThreadPool pool(static_cast<std::size_t>(threads));
    return run_stats(map, maps_dir, cfg, stats_cache, pool, table);
  }

  const fs::path file = wdt::resolve_map(map, maps_dir);
  const wdt::FloorPlan plan = wdt::load_floor_plan(file, wdt::LoadOptions{false});
  std::vector<wdt::Target> todo;
  if (all) {
    todo = plan.spec.targets;
  } else {
    const int id = target_given ? target : 1;
    for (const auto& t : plan.spec.targets)
      if (t.id == id) todo.push_back(t);
    if (todo.empty())
      throw wdt::Error(file.string(), "targets", "no target with id " + std::to_string(id));
  }
  if (todo.empty()) throw wdt::Error(file.string(), "targets", "the map has no targets");
  // A transmitter outside the floor has no field to speak of (every statistic would be NaN).
  for (const wdt::Target& t : todo) {
    const wdt::GridIndex c = plan.grid.spec().cell_of(t.position);
    if (!plan.grid.spec().contains(c) || plan.grid.cells()(c) == wdt::CellState::kOutside)
      throw wdt::Error(file.string(), "targets (id " + std::to_string(t.id) + ")",
                       "target (" + std::to_string(t.position.x()) + ", " + std::to_string(t.position.y()) +
                           ") is outside the floor");
  }
  const fs::path cache_dir = cache == "none" ? fs::path() : cache.empty() ? fs::path(out) / "cache" : fs::path(cache);
  // Before tracing: the pictures must have somewhere to go.
  {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out))
      throw wdt::Error(out, "--out", "cannot create the folder" + (ec ? ": " + ec.message() : std::string()));
  }

  wdt::ThreadPool pool(static_cast<std::size_t>(threads));
  std::printf("map %s: %zu free cells, %zu triangles, %zu threads\n", plan.spec.name.c_str(),
              plan.grid.free_count(), plan.scene.mesh().triangle_count(), pool.size());
  for (const wdt::Target& t : todo) {
    const auto t0 = std::chrono::steady_clock::now();
    bool from_cache = false;
    wdt::Progress progress(plan.spec.name + std::to_string(t.id), plan.grid.free_count(), "cells");
    const wdt::WirelessField field = wdt::load_or_trace_field(plan, t.position, cfg, cache_dir, pool,
                                                              &progress, &from_cache);
    progress.finish();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const wdt::FieldStats st = wdt::field_stats(field);
    if (st.cells == 0 || !std::isfinite(st.mean_total_snr_db))
      throw wdt::Error(file.string(), "targets (id " + std::to_string(t.id) + ")",
                       "no floor cell receives the target's signal");
    std::printf("%s%d at (%.2f, %.2f) [%s]: %s in %.3f s\n", plan.spec.name.c_str(), t.id,
                t.position.x(), t.position.y(), std::string(wdt::category_name(t.category)).c_str(),
                from_cache ? "cached" : "traced", secs);
    std::printf("  cells %zu: LOS %zu, 1-NLOS %zu, 2+-NLOS %zu, outage %zu\n", st.cells, st.los,
                st.nlos1, st.nlos2, st.outage);
    std::printf("  total SNR mean %.1f dB, max %.1f dB\n", st.mean_total_snr_db, st.max_total_snr_db);
    std::printf("  mean SNR drop 1-NLOS -> nearest 2+-NLOS: %.1f dB (paper: 25.2 dB)\n",
                st.mean_drop_nlos1_to_nlos2_db);
    std::printf("  adjacent LOS/1-NLOS pairs within 3 dB: %.1f %% of %zu\n",
                100.0 * st.adjacent_within_3db, st.adjacent_pairs);
    // Link state at the start pose, as the target categories are defined.
    const wdt::GridIndex s = field.spec().cell_of(plan.spec.start.position());
    if (field.has(s)) {
      const wdt::Channel& c = field.at(s);
      std::printf("  at the start: link state %d%s, total SNR %.1f dB\n", static_cast<int>(c.link_state),
                  c.outage ? " (outage)" : "", c.total_snr_db);
    }
    const fs::path prefix = fs::path(out) / (plan.spec.name + std::to_string(t.id));
    wdt::write_field_images(field, plan.grid, prefix);
    std::printf("  wrote %s_{snr,link,aoa}.png\n", prefix.string().c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return wdt::run_tool("wdt_trace", [&] { return run(argc, argv); });
}
