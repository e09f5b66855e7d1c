// wdt_mapgen: generates the shipped floor plans (maps A..U) or a custom one, and checks a maps
// folder by loading every map file the way the simulator does.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "wdt/core/cli.hpp"
#include "wdt/core/error.hpp"
#include "wdt/mapgen/generator.hpp"
#include "wdt/mapgen/map_writer.hpp"
#include "wdt/scene/map_file.hpp"

namespace {

namespace fs = std::filesystem;

void print_written(const wdt::GeneratedMap& m, const wdt::MapFiles& f) {
  std::printf("%s: %s %s seed %llu, %.1f x %.1f m, %zu rooms, %zu doors, %zu boxes, %zu free cells -> %s\n",
              m.name.c_str(), m.split.empty() ? "custom" : m.split.c_str(),
              std::string(wdt::topology_name(m.topology)).c_str(), static_cast<unsigned long long>(m.seed),
              m.width / 1000.0, m.depth / 1000.0, m.rooms.size(), m.doors.size(), m.boxes.size(), m.free_cells,
              f.yaml.string().c_str());
}

/// Loads every *.yaml in the folder; one line per map; returns the number of failures.
int check_maps(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw wdt::Error(dir.string(), "", "not a folder");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw wdt::Error(dir.string(), "", "no *.yaml map files");
  int failures = 0;
  for (const fs::path& f : files) {
    try {
      const wdt::FloorPlan plan = wdt::load_floor_plan(f);
      const wdt::Aabb3& b = plan.scene.bounds();
      const std::size_t free_cells = plan.grid.free_count();
      const std::size_t reach = static_cast<std::size_t>(
          std::count(plan.reachable.data().begin(), plan.reachable.data().end(), std::uint8_t{1}));
      std::printf("%s: %.2f x %.2f m, %zu triangles, %zu free cells, %.1f %% reachable, %zu targets\n",
                  plan.spec.name.c_str(), b.hi.x() - b.lo.x(), b.hi.y() - b.lo.y(),
                  plan.scene.mesh().triangle_count(), free_cells,
                  free_cells ? 100.0 * static_cast<double>(reach) / static_cast<double>(free_cells) : 0.0,
                  plan.spec.targets.size());
    } catch (const wdt::Error& e) {
      std::fprintf(stderr, "wdt_mapgen: error: %s\n", e.what());
      ++failures;
    }
  }
  return failures;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"wdt_mapgen: deterministic indoor floor plans (maps A..U) and map checks"};
  std::string out = "maps", maps, check, topology, name = "custom";
  std::uint64_t seed = 0;
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_option("--maps", maps, "catalog maps to generate: A..U, A,C,F, A..C,P");
  wdt::BoundedOptions bounded;
  bounded.add(app, "--seed", seed, std::uint64_t{0}, std::uint64_t{INT64_MAX},
              "seed of a custom map (with --topology)");
  app.add_option("--topology", topology, "topology of a custom map: " + wdt::topology_names());
  app.add_option("--name", name, "file name of a custom map")->capture_default_str();
  app.add_option("--check", check, "load every maps/*.yaml in this folder and print a summary");
  if (const auto rc = wdt::parse_command_line(app, "wdt_mapgen", argc, argv)) return *rc;
  return wdt::run_tool("wdt_mapgen", [&] {
    bounded.check();
    const int modes = (maps.empty() ? 0 : 1) + (topology.empty() ? 0 : 1) + (check.empty() ? 0 : 1);
    if (modes != 1)
      throw wdt::Error("give exactly one of --maps LIST, --topology NAME (with --seed), --check DIR");
    if (!check.empty()) {
      const int failures = check_maps(check);
      return failures == 0 ? 0 : 2;
    }
    if (!maps.empty()) {
      for (const std::string& n : wdt::parse_map_list(maps)) {
        const wdt::GeneratedMap m = wdt::generate_catalog_map(n);
        print_written(m, wdt::write_map_files(m, out));
      }
      return 0;
    }
    const auto t = wdt::topology_from_name(topology);
    if (!t)
      throw wdt::Error("--topology", "",
                       "unknown topology '" + topology + "' (known: " + wdt::topology_names() + ")");
    const wdt::GeneratedMap m = wdt::generate_map(seed, *t, name, "");
    print_written(m, wdt::write_map_files(m, out));
    return 0;
  });
}
