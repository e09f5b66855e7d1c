// wdt_mapping_step_speed [FLOORS] [ROUNDS]: the simulator's mapping step on the real test floors
// (FLOORS: comma-separated map names, default P,Q,R,S,T,U; ROUNDS default 7): the OctoMap insertion
// and incremental projection of OccupancyMap (dense leaf handles, saturated voxels skipped) against
// its reference_path (plain OctoMap: every voxel updated from the root, projection by tree search),
// measured in the same run, plus the depth fan (cast_depth_scan) for scale. Both insertion paths
// build the same tree bit for bit (tests/sim/fast_paths_test.cpp). The scans are those of a walk
// of 1000 moves and turns per floor (one episode each); the paths alternate round by round and
// the table gives the median per-round thread CPU time, so a shared machine's load hurts neither.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "wdt/core/error.hpp"
#include "wdt/core/rng.hpp"
#include "wdt/mapping/occupancy_map.hpp"
#include "wdt/scene/map_file.hpp"
#include "wdt/sim/sensors.hpp"

namespace {

using namespace wdt;

struct Walk {
  std::shared_ptr<const FloorPlan> plan;
  std::vector<Pose2> poses;
};

// 1000 poses of a walk from the start: forward when free (60 %), else a 10 deg turn.
Walk make_walk(const std::string& floor) {
  Walk w;
  w.plan = std::make_shared<const FloorPlan>(
      load_floor_plan(std::string(WDT_SOURCE_DIR) + "/maps/" + floor + ".yaml"));
  Rng rng(derive_seed({std::string_view("mapping step speed"), std::string_view(floor)}));
  Pose2 p = w.plan->spec.start;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 to = p.position() + 0.25 * Vec2(std::cos(p.phi), std::sin(p.phi));
    if (rng.uniform() < 0.6 && w.plan->grid.segment_free(p.position(), to))
      p = Pose2{to.x(), to.y(), p.phi};
    else
      p.phi = wrap_angle(p.phi + deg2rad(rng.uniform() < 0.5 ? 10.0 : -10.0));
    w.poses.push_back(p);
  }
  return w;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU seconds to cast every walk's fans.
double time_fans(const std::vector<Walk>& walks, std::vector<DepthScan>* keep) {
  const DepthConfig depth;
  DepthScan scan;
  const double t0 = cpu_seconds();
  for (const Walk& w : walks) {
    for (const Pose2& p : w.poses) {
      cast_depth_scan(w.plan->scene, p, w.plan->grid.options().floor_z, depth, scan);
      if (keep != nullptr) keep->push_back(scan);
    }
  }
  return cpu_seconds() - t0;
}

// CPU seconds to insert and project every walk's scans (one episode per walk).
double time_maps(const std::vector<Walk>& walks, const std::vector<DepthScan>& scans, bool reference) {
  OccupancyMapOptions o;
  o.reference_path = reference;
  OccupancyMap map(o);
  std::vector<float> out(2 * 96 * 96);
  const DepthConfig depth;
  std::size_t k = 0;
  const double t0 = cpu_seconds();
  for (const Walk& w : walks) {
    map.reset(w.plan->spec.start);
    std::fill(out.begin(), out.end(), 0.0f);
    for (const Pose2& p : w.poses) {
      map.insert_scan(p, scans[k++], depth.height);
      map.project_incremental(out.data());
    }
  }
  return cpu_seconds() - t0;
}

int run(int argc, char** argv) {
  std::vector<std::string> floors = {"P", "Q", "R", "S", "T", "U"};
  if (argc > 1) {
    floors.clear();
    for (std::string s = argv[1]; !s.empty();) {
      const auto comma = s.find(',');
      floors.push_back(s.substr(0, comma));
      s = comma == std::string::npos ? "" : s.substr(comma + 1);
    }
  }
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 7;
  if (rounds < 1 || rounds > 1000) throw Error("", "ROUNDS", "must be in 1..1000");
  std::vector<Walk> walks;
  for (const std::string& f : floors) walks.push_back(make_walk(f));
  std::vector<DepthScan> scans;
  time_fans(walks, &scans);
  const double steps = static_cast<double>(scans.size());
  std::vector<double> fan, map_old, map_new;
  for (int r = 0; r < rounds; ++r) {
    fan.push_back(time_fans(walks, nullptr));
    map_old.push_back(time_maps(walks, scans, true));
    map_new.push_back(time_maps(walks, scans, false));
  }
  const double f = median(fan), mo = median(map_old), mn = median(map_new);
  std::printf("mapping step on %zu floors, %.0f scans, median of %d rounds (CPU us per scan)\n",
              floors.size(), steps, rounds);
  std::printf("| part | reference path | fast path | ratio |\n|---|---:|---:|---:|\n");
  std::printf("| insertion + projection | %.2f | %.2f | %.2fx |\n", 1e6 * mo / steps, 1e6 * mn / steps,
              mo / mn);
  std::printf("| with the depth fan (64 beams, %.2f) | %.2f | %.2f | %.2fx |\n", 1e6 * f / steps,
              1e6 * (f + mo) / steps, 1e6 * (f + mn) / steps, (f + mo) / (f + mn));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const wdt::Error& e) {
    std::fprintf(stderr, "wdt_mapping_step_speed: error: %s\n", e.what());
    return 2;
  }
}
