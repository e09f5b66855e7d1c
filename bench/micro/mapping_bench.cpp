// Mapping and planning costs per environment step (bench/: the env step with mapping must
// reach 20k steps/s/core, so mapping + planning must stay well under 50 us per step).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "planning/robot_map.hpp"
#include "planning/test_grids.hpp"
#include "wdt/mapping/occupancy_map.hpp"
#include "wdt/planning/fewest_actions.hpp"
#include "wdt/planning/frontiers.hpp"
#include "wdt/planning/local_planner.hpp"

namespace wdt {
namespace {

// Ranges of a 90 deg fan inside the box [0, 10] x [0, 10] m (analytic ray-box distances).
DepthScan box_scan(const Pose2& p, int beams) {
  DepthScan s;
  for (int i = 0; i < beams; ++i) {
    const double a = deg2rad(-45.0 + 90.0 * i / (beams - 1));
    const double c = std::cos(p.phi + a), sn = std::sin(p.phi + a);
    double t = 1e9;
    if (c > 1e-12) t = std::min(t, (10.0 - p.x) / c);
    if (c < -1e-12) t = std::min(t, -p.x / c);
    if (sn > 1e-12) t = std::min(t, (10.0 - p.y) / sn);
    if (sn < -1e-12) t = std::min(t, -p.y / sn);
    s.add(a, t, t <= s.max_range);
  }
  return s;
}

// A walk of 400 poses around the box: forwards with a turn every few steps.
std::vector<Pose2> walk() {
  std::vector<Pose2> out;
  Pose2 p{5.0, 5.0, 0.0};
  for (int i = 0; i < 400; ++i) {
    p.phi = wrap_angle(p.phi + deg2rad(i % 5 == 0 ? 10.0 : 0.0));
    Pose2 n{p.x + 0.25 * std::cos(p.phi), p.y + 0.25 * std::sin(p.phi), p.phi};
    if (n.x > 1.0 && n.x < 9.0 && n.y > 1.0 && n.y < 9.0) p = n;
    else p.phi = wrap_angle(p.phi + deg2rad(90.0));
    out.push_back(p);
  }
  return out;
}

// Args: resolution in mm, beams, incremental (1) or full (0) projection.
void BM_InsertAndProject(benchmark::State& st) {
  OccupancyMapOptions o;
  o.resolution = st.range(0) > 1000 ? static_cast<double>(st.range(0)) * 1e-6 : static_cast<double>(st.range(0)) * 1e-3;
  const int beams = static_cast<int>(st.range(1));
  const bool incremental = st.range(2) != 0;
  const std::vector<Pose2> poses = walk();
  std::vector<DepthScan> scans;
  for (const Pose2& p : poses) scans.push_back(box_scan(p, beams));
  OccupancyMap map(o);
  std::vector<float> out(2 * 96 * 96, 0.0f);
  std::size_t k = 0;
  map.reset(poses[0]);
  for (auto _ : st) {
    if (k == poses.size()) {  // a new episode every 400 steps, as the simulator does
      k = 0;
      st.PauseTiming();
      map.reset(poses[0]);
      std::fill(out.begin(), out.end(), 0.0f);
      st.ResumeTiming();
    }
    map.insert_scan(poses[k], scans[k], 1.0);
    if (incremental) map.project_incremental(out.data());
    else map.project(out.data());
    benchmark::DoNotOptimize(out.data());
    ++k;
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_InsertAndProject)
    ->ArgNames({"res_mm", "beams", "incr"})
    ->Args({250, 64, 1})->Args({125, 64, 1})->Args({125, 32, 1})->Args({125, 64, 0})
    ->Args({62500, 64, 1})->Args({50, 64, 1})->Args({50, 32, 1})
    ->Unit(benchmark::kMicrosecond);

// fewest_actions on the 96 x 96 office floor. Arg: 0 same room (5.4 m), 1 far corner (28 m).
void BM_FewestActions(benchmark::State& st) {
  const FloorGrid g = test::office_floor();
  const Vec2 target = st.range(0) == 0 ? Vec2(5.0, 6.5) : Vec2(22.0, 22.0);
  for (auto _ : st) {
    auto r = fewest_actions(g, Pose2{2.0, 2.0, 0.0}, target, ActionSteps{});
    benchmark::DoNotOptimize(r);
    st.counters["actions"] = r ? r->count : -1;
    st.counters["states"] = static_cast<double>(r ? r->states : 0);
  }
}
BENCHMARK(BM_FewestActions)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

// LocalPlanner::next_action on a 96 x 96 explored map with walls; Arg: subgoal distance in dm.
void BM_LocalPlannerNextAction(benchmark::State& st) {
  const FloorGrid g = test::office_floor();
  std::vector<std::string> rows(96, std::string(96, '.'));
  for (int iy = 0; iy < 96; ++iy)
    for (int ix = 0; ix < 96; ++ix)
      if (!g.free(GridIndex{ix, iy})) rows[static_cast<std::size_t>(95 - iy)][static_cast<std::size_t>(ix)] = '#';
  const test::RobotMap map(rows);
  LocalPlanner lp;
  const double d = static_cast<double>(st.range(0)) / 10.0;
  const Pose2 pose{2.0, 2.0, 0.3};
  for (auto _ : st) {
    auto r = lp.next_action(pose, map.view(), Vec2(2.0 + d * 0.8, 2.0 + d * 0.6), ActionSteps{});
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_LocalPlannerNextAction)->Arg(5)->Arg(25)->Arg(150)->Unit(benchmark::kMicrosecond);

void BM_Frontiers(benchmark::State& st) {
  std::vector<std::string> rows(96, std::string(96, '?'));
  for (int iy = 30; iy < 60; ++iy)
    for (int ix = 30; ix < 70; ++ix) rows[static_cast<std::size_t>(iy)][static_cast<std::size_t>(ix)] = '.';
  const test::RobotMap map(rows);
  for (auto _ : st) {
    auto cl = frontiers(map.view());
    auto c = choose_frontier(cl, Pose2{12.0, 12.0, 0.0}, map.view());
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_Frontiers)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace wdt

BENCHMARK_MAIN();
