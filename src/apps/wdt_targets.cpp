// wdt_targets: choose each map's 10 targets by category with the tracer -- targets 1-3 LOS,
// 4-6 1-NLOS, 7-10 2+-NLOS from the fixed start -- and rewrite the map's YAML targets and PNG.
//
// Reciprocity makes it cheap: one grid trace with the transmitter at the start (robot antenna
// height rx_height) and receivers at every free cell at the target antenna height (tx_height)
// gives the link state from the start for every candidate cell at once. Within each category the
// targets are drawn by randomised farthest-point sampling (seeded from the map name) among cells
// that are reachable, not in outage (3 dB margin), have all 8 neighbours free, and lie >= 3 m from the start and
// from every chosen target; each choice is then verified with a forward trace (Tx at the target,
// Rx at the start) and rejected if the link state differs.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "wdt/core/cli.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/rng.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/mapgen/generator.hpp"
#include "wdt/mapgen/map_writer.hpp"
#include "wdt/rf/field_builder.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kMinSeparation = 3.0;  // m: from the start and between targets
constexpr double kSnrMarginDb = 3.0;    // dB above detection at the start (reciprocal trace)
constexpr int kPerCategory[3] = {3, 3, 4};
constexpr const char* kCategoryText[3] = {"LOS", "1-NLOS", "2+-NLOS"};

struct Cell {
  wdt::Vec2 p;
  double snr = 0.0;
};

/// The 10 targets of one map; throws Error naming the map if a category cannot be filled.
std::vector<wdt::Target> choose_targets(const wdt::FloorPlan& plan, const wdt::Tracer& tracer,
                                        wdt::ThreadPool& pool, bool verbose) {
  const wdt::GridSpec& g = plan.grid.spec();
  const double floor_z = plan.grid.options().floor_z;
  const wdt::Vec2 start = plan.spec.start.position();
  const wdt::Vec3 tx_start(start.x(), start.y(), floor_z + plan.spec.rx_height);
  auto free_at = [&](int ix, int iy) {
    const wdt::GridIndex c{ix, iy};
    return g.contains(c) && plan.grid.cells().data()[g.linear(c)] == wdt::CellState::kFree;
  };
  std::vector<std::uint8_t> mask(g.size(), 0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const wdt::GridIndex c = g.unlinear(i);
    if (plan.reachable.data()[i] == 0) continue;
    bool ok = true;
    for (int dy = -1; dy <= 1 && ok; ++dy)
      for (int dx = -1; dx <= 1 && ok; ++dx) ok = free_at(c.ix + dx, c.iy + dy);
    if (ok && (g.center(c) - start).norm() >= kMinSeparation) mask[i] = 1;
  }
  // Reciprocal trace: Tx at the start, receivers at the targets' antenna height.
  auto paths = tracer.trace_grid(tx_start, g, floor_z + plan.spec.tx_height, mask, pool);
  std::vector<Cell> by_cat[3];
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (mask[i] == 0) continue;
    const wdt::Channel ch = wdt::make_channel(std::move(paths[i]), tracer.config().radio);
    // Not in outage, with a 3 dB margin so that a small tracer change does not flip it.
    if (ch.outage || ch.total_snr_db < tracer.config().radio.detection_snr_db + kSnrMarginDb) continue;
    by_cat[static_cast<int>(ch.link_state)].push_back(Cell{g.center(g.unlinear(i)), ch.total_snr_db});
  }
  if (verbose)
    std::printf("map %s: candidate cells LOS %zu, 1-NLOS %zu, 2+-NLOS %zu\n", plan.spec.name.c_str(),
                by_cat[0].size(), by_cat[1].size(), by_cat[2].size());
  wdt::Rng rng(wdt::derive_seed({"wdt_targets", plan.spec.name}));
  std::vector<wdt::Vec2> chosen{start};  // the start counts for the spreading, not as a target
  std::vector<wdt::Target> out;
  int forward = 0, rejected = 0;
  for (int cat = 0; cat < 3; ++cat) {
    std::vector<Cell>& cells = by_cat[cat];
    std::vector<std::uint8_t> dead(cells.size(), 0);
    for (int k = 0; k < kPerCategory[cat]; ++k) {
      bool done = false;
      while (!done) {
        // Distance of every live cell to the chosen set; draw among the cells at least half as
        // far as the farthest one (farthest-point sampling, randomised by the map's seed).
        std::vector<double> dist(cells.size(), 0.0);
        double best = 0.0;
        for (std::size_t i = 0; i < cells.size(); ++i) {
          if (dead[i] != 0) continue;
          double d = 1e300;
          for (const wdt::Vec2& c : chosen) d = std::min(d, (cells[i].p - c).norm());
          dist[i] = d;
          if (d < kMinSeparation) dead[i] = 1;
          else best = std::max(best, d);
        }
        std::vector<std::size_t> pool_idx;
        for (std::size_t i = 0; i < cells.size(); ++i)
          if (dead[i] == 0 && dist[i] >= 0.5 * best) pool_idx.push_back(i);
        if (pool_idx.empty())
          throw wdt::Error(plan.spec.file.string(), "targets",
                           "map " + plan.spec.name + ": cannot place " + std::to_string(kPerCategory[cat]) + " " +
                               kCategoryText[cat] + " targets (" + std::to_string(k) + " placed, " +
                               std::to_string(cells.size()) + " candidate cells)");
        const std::size_t pick = pool_idx[rng.below(pool_idx.size())];
        dead[pick] = 1;
        // Forward check: the target transmits, the robot receives at the start.
        const wdt::Vec3 tx = wdt::tx_position(plan, cells[pick].p);
        ++forward;
        const wdt::Channel ch = wdt::make_channel(
            tracer.trace(tx, wdt::Vec3(start.x(), start.y(), wdt::rx_height_z(plan))), tracer.config().radio);
        if (ch.outage || static_cast<int>(ch.link_state) != cat) {
          ++rejected;
          continue;
        }
        chosen.push_back(cells[pick].p);
        wdt::Target t;
        t.id = static_cast<int>(out.size()) + 1;
        t.position = cells[pick].p;
        t.category = static_cast<wdt::TargetCategory>(cat);
        out.push_back(t);
        if (verbose)
          std::printf("  %s%d (%.3f, %.3f) %s, %.1f dB at the start\n", plan.spec.name.c_str(), t.id,
                      t.position.x(), t.position.y(), kCategoryText[cat], ch.total_snr_db);
        done = true;
      }
    }
  }
  if (verbose) std::printf("  %d forward traces, %d rejected\n", forward, rejected);
  return out;
}

int run(int argc, char** argv) {
  CLI::App app{"Choose every map's targets by category (LOS 1-3, 1-NLOS 4-6, 2+-NLOS 7-10) with the "
               "tracer and rewrite the map's YAML and PNG."};
  std::string maps = "A..U";
  std::string maps_dir = "maps";
  int threads = 0;
  bool quiet = false;
  wdt::BoundedOptions bounded;
  app.add_option("--maps", maps, "maps to process: A..U, a list A,C,P or a range")->capture_default_str();
  app.add_option("--maps-dir", maps_dir, "folder of the map files (rewritten in place)")->capture_default_str();
  bounded.add(app, "--threads", threads, 0, static_cast<int>(wdt::kMaxThreads),
              "worker threads (0 = all cores)");
  app.add_flag("--quiet", quiet, "print nothing but errors");
  if (const auto rc = wdt::parse_command_line(app, "wdt_targets", argc, argv)) return *rc;
  bounded.check();
  const std::vector<std::string> names = wdt::parse_map_list(maps);
  wdt::ThreadPool pool(static_cast<std::size_t>(threads));
  const wdt::TracerConfig cfg;  // the defaults the field uses
  for (const std::string& name : names) {
    const fs::path yaml = fs::path(maps_dir) / (name + ".yaml");
    if (!fs::exists(yaml)) throw wdt::Error(yaml.string(), "", "map file not found");
    const wdt::FloorPlan plan = wdt::load_floor_plan(yaml, wdt::LoadOptions{false});
    const wdt::Tracer tracer(plan.scene, cfg);
    const std::vector<wdt::Target> targets = choose_targets(plan, tracer, pool, !quiet);
    wdt::MapSpec spec = wdt::load_map_spec(yaml);
    spec.targets = targets;
    wdt::write_file_atomic(yaml, wdt::map_spec_to_yaml(spec));
    // PNG: the generator's picture of the catalog map with the final, coloured targets.
    wdt::GeneratedMap gm = wdt::generate_catalog_map(name);
    gm.targets.clear();
    std::vector<wdt::TargetCategory> cats;
    for (const wdt::Target& t : targets) {
      gm.targets.push_back(t.position);
      cats.push_back(t.category);
    }
    const std::vector<std::uint8_t> png = wdt::map_to_png(gm, cats);
    wdt::write_file_atomic(fs::path(maps_dir) / (name + ".png"),
                           std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return wdt::run_tool("wdt_targets", [&] { return run(argc, argv); });
}
