#include "wdt/floorgen/generated_floors.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstdio>
#include <sstream>
#include <system_error>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/progress.hpp"
#include "wdt/core/rng.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/floorgen/target_choice.hpp"
#include "wdt/mapgen/map_writer.hpp"
#include "wdt/rf/field_builder.hpp"
#include "wdt/scene/map_file.hpp"

namespace wdt {

namespace fs = std::filesystem;

namespace {

/// Bump when what a cached floor folder holds, or how its targets are chosen, changes.
constexpr std::uint64_t kFloorCacheVersion = 1;
constexpr const char* kKeyFile = "floor.key";

template <typename T>
bool parse_number(std::string_view s, T& v) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty();
}

/// What a cached floor must match: the tracer's view of its scene and grid from the start
/// (every tracer and radio setting, the materials, the traced cells) and the cache version.
std::uint64_t floor_key(const FloorPlan& plan, const TracerConfig& tracer) {
  const Vec2 s = plan.spec.start.position();
  const double floor_z = plan.grid.options().floor_z;
  const std::uint64_t k =
      field_cache_key(plan.scene, plan.grid, Vec3(s.x(), s.y(), floor_z + plan.spec.rx_height),
                      floor_z + plan.spec.tx_height, tracer);
  return mix64(k ^ mix64(kFloorCacheVersion));
}

/// The cached floor in dir when it is the one asked for; nullopt otherwise (missing, stale,
/// half-written: a folder only ever appears whole, by rename).
std::optional<GeneratedFloor> cached_floor(std::uint64_t seed, int index, const fs::path& dir,
                                           const TracerConfig& tracer) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / kKeyFile, ec)) return std::nullopt;
  std::istringstream in(read_file(dir / kKeyFile));
  int attempt = -1;
  std::string key_hex;
  if (!(in >> attempt >> key_hex) || attempt < 0 || attempt >= kMaxFloorAttempts) return std::nullopt;
  const GeneratedMap gm = generate_test_floor(seed, index, attempt);
  const fs::path obj = dir / (gm.name + ".obj"), yaml = dir / (gm.name + ".yaml");
  if (!fs::is_regular_file(obj, ec) || read_file(obj) != map_to_obj(gm, gm.name + ".mtl"))
    return std::nullopt;
  try {
    const FloorPlan plan = load_floor_plan(yaml);
    if (hex64(floor_key(plan, tracer)) != key_hex) return std::nullopt;
  } catch (const Error&) {
    return std::nullopt;
  }
  return GeneratedFloor{gm.name, dir, yaml, attempt, true};
}

}  // namespace

std::optional<GeneratedFloorsRequest> parse_generated_floors(std::string_view entry,
                                                             const std::string& option) {
  if (!entry.starts_with("gen:")) return std::nullopt;
  const std::string text(entry);
  const std::string_view rest = entry.substr(4);
  const auto colon = rest.find(':');
  GeneratedFloorsRequest r;
  const std::string_view n = rest.substr(0, colon);
  if (!parse_number(n, r.count) || r.count < 1 || r.count > kMaxGeneratedFloors)
    throw Error("", option,
                "bad generated floors '" + text + "': N must be 1.." + std::to_string(kMaxGeneratedFloors) +
                    " (gen:N or gen:N:SEED)");
  if (colon != std::string_view::npos) {
    const std::string_view s = rest.substr(colon + 1);
    std::int64_t seed = -1;
    if (!parse_number(s, seed) || seed < 0)
      throw Error("", option, "bad generated floors '" + text + "': SEED must be an integer 0..2^63-1");
    r.seed = static_cast<std::uint64_t>(seed);
  }
  return r;
}

std::string generated_floor_name(std::uint64_t seed, int index) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "g%llu-%03d", static_cast<unsigned long long>(seed), index + 1);
  return buf;
}

Topology generated_floor_topology(int index) {
  static constexpr Topology kTest[] = {Topology::kLShape, Topology::kUShape, Topology::kApartment};
  return kTest[index % 3];
}

std::uint64_t generated_floor_seed(std::uint64_t seed, int index, int attempt) {
  // 63 bits as wdt_mapgen's --seed; the catalog's seeds are 101..206, which a 63-bit hash misses.
  std::uint64_t s = derive_seed({"wdt generated floor", seed, index, attempt}) & 0x7FFFFFFFFFFFFFFFULL;
  for (const CatalogEntry& e : map_catalog())
    if (e.seed == s) s = mix64(s) & 0x7FFFFFFFFFFFFFFFULL;
  return s;
}

GeneratedMap generate_test_floor(std::uint64_t seed, int index, int attempt) {
  return generate_map(generated_floor_seed(seed, index, attempt), generated_floor_topology(index),
                      generated_floor_name(seed, index), "test");
}

GeneratedFloor prepare_generated_floor(std::uint64_t seed, int index, const fs::path& floors_dir,
                                       const TracerConfig& tracer, ThreadPool& pool,
                                       const std::function<void(const std::string&)>& log) {
  const std::string name = generated_floor_name(seed, index);
  const fs::path dir = floors_dir / name;
  if (auto cached = cached_floor(seed, index, dir, tracer)) return *cached;
  // A staging folder per process and call; the finished floor is renamed into place whole.
  static std::atomic<int> counter{0};
  const fs::path staging =
      floors_dir / (name + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::error_code ec;
  std::string last_problem;
  for (int attempt = 0; attempt < kMaxFloorAttempts; ++attempt) {
    fs::remove_all(staging, ec);
    GeneratedMap gm;
    try {
      gm = generate_test_floor(seed, index, attempt);
    } catch (const Error& e) {
      last_problem = e.what();
      continue;
    }
    const MapFiles files = write_map_files(gm, staging);
    std::vector<Target> targets;
    std::uint64_t key = 0;
    try {
      const FloorPlan candidates = load_floor_plan(files.yaml, LoadOptions{false});
      targets = choose_categorised_targets(candidates, Tracer(candidates.scene, tracer), pool, log);
      MapSpec spec = load_map_spec(files.yaml);
      spec.targets = targets;
      write_file_atomic(files.yaml, map_spec_to_yaml(spec));
      key = floor_key(load_floor_plan(files.yaml), tracer);
    } catch (const Error& e) {
      // This layout cannot hold the 10 categorised targets: the next attempt replaces it.
      last_problem = e.what();
      continue;
    }
    gm.targets.clear();
    std::vector<TargetCategory> categories;
    for (const Target& t : targets) {
      gm.targets.push_back(t.position);
      categories.push_back(t.category);
    }
    const std::vector<std::uint8_t> png = map_to_png(gm, categories);
    write_file_atomic(files.png, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    write_file_atomic(staging / kKeyFile, std::to_string(attempt) + " " + hex64(key) + "\n");
    fs::remove_all(dir, ec);  // a stale floor (another generator or tracer)
    fs::rename(staging, dir, ec);
    if (ec) {
      // Another process put the same floor in place first: use it if it is valid.
      fs::remove_all(staging, ec);
      if (auto cached = cached_floor(seed, index, dir, tracer)) return *cached;
      throw Error(dir.string(), "", "cannot put the generated floor in place");
    }
    return GeneratedFloor{name, dir, dir / (name + ".yaml"), attempt, false};
  }
  fs::remove_all(staging, ec);
  throw Error(dir.string(), "",
              "no layout of generated floor " + name + " holds 10 categorised targets after " +
                  std::to_string(kMaxFloorAttempts) + " attempts (last: " + last_problem + ")");
}

std::vector<std::string> expand_generated_maps(const std::vector<std::string>& entries,
                                               const fs::path& floors_dir, const TracerConfig& tracer,
                                               ThreadPool& pool, bool progress,
                                               std::vector<GeneratedFloor>* floors,
                                               const std::string& option) {
  std::vector<std::string> out;
  const auto add = [&](const std::string& m) {
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  };
  for (const std::string& entry : entries) {
    const auto request = parse_generated_floors(entry, option);
    if (!request) {
      add(entry);
      continue;
    }
    Progress line("generating floors " + entry, static_cast<std::size_t>(request->count), "floors", progress);
    bool generated = false;
    for (int i = 0; i < request->count; ++i) {
      GeneratedFloor f = prepare_generated_floor(request->seed, i, floors_dir, tracer, pool);
      generated = generated || !f.from_cache;
      add(f.yaml.string());
      if (floors != nullptr) floors->push_back(std::move(f));
      line.tick();
    }
    if (generated)
      line.finish();
    else
      line.discard();
  }
  return out;
}

void write_generated_floor(const GeneratedFloor& floor, const fs::path& dir) {
  for (const char* ext : {".obj", ".mtl", ".yaml", ".png"}) {
    const fs::path from = floor.dir / (floor.name + ext);
    write_file_atomic(dir / (floor.name + ext), read_file(from));
  }
}

}  // namespace wdt
