// wdt_targets: choose each map's 10 targets by category with the tracer -- targets 1-3 LOS,
// 4-6 1-NLOS, 7-10 2+-NLOS from the fixed start -- and rewrite the map's YAML targets and PNG.
// How they are chosen: wdt/floorgen/target_choice.hpp (generated test floors choose theirs the
// same way).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "wdt/core/cli.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/rng.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/floorgen/target_choice.hpp"
#include "wdt/mapgen/generator.hpp"
#include "wdt/mapgen/map_writer.hpp"
#include "wdt/rf/field_builder.hpp"

namespace fs = std::filesystem;

namespace {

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
    std::function<void(const std::string&)> log;
    if (!quiet) log = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
    const std::vector<wdt::Target> targets = wdt::choose_categorised_targets(plan, tracer, pool, log);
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
