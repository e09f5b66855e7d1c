// rf micro-benchmarks, one run: raw Embree rtcIntersect1 rays/s on a scene, the tracer's
// rays/s (Embree queries issued while tracing a full field / wall time of that field), and the
// time per full field (the defaults: depth 3, diffraction, 3 transmissions, 50k SBR rays). The
// scene is maps/P.yaml when present (WDT_RF_BENCH_MAP overrides), else a generated 4 x 4 room
// box floor (24 x 24 m).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>

#include "rf/rf_scenes.hpp"
#include "scene/embree_access.hpp"
#include "wdt/core/rng.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/rf/coefficient_table.hpp"
#include "wdt/rf/field_builder.hpp"

namespace {

/// CPU seconds of the whole process (every thread): on a machine shared with other jobs the
/// tracer's CPU time per field is a steadier figure than its wall time.
double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct BenchScene {
  wdt::Scene scene;
  wdt::FloorGrid grid;
  wdt::Vec3 tx;
  double rx_z = 1.0;
  std::string name;
};

const BenchScene& bench_scene() {
  static const BenchScene s = [] {
    BenchScene b;
    namespace fs = std::filesystem;
    const char* env = std::getenv("WDT_RF_BENCH_MAP");
    const fs::path map = env != nullptr ? fs::path(env) : fs::path(WDT_SOURCE_DIR) / "maps" / "P.yaml";
    if (fs::exists(map)) {
      wdt::FloorPlan plan = wdt::load_floor_plan(map, wdt::LoadOptions{false});
      b.scene = plan.scene;
      b.grid = plan.grid;
      const wdt::Vec2 t = plan.spec.targets.empty() ? plan.spec.start.position() : plan.spec.targets[0].position;
      b.tx = wdt::tx_position(plan, t);
      b.rx_z = wdt::rx_height_z(plan);
      b.name = map.string();
    } else {
      wdt::test::RoomsSpec rs;
      rs.rooms_x = 4;
      rs.rooms_y = 4;
      rs.room = 6.0;
      b.scene = wdt::Scene(wdt::test::make_rooms(rs));
      b.grid = wdt::FloorGrid::build(b.scene, wdt::FloorGridOptions{});
      b.tx = wdt::Vec3(9.0, 9.0, 1.5);
      b.name = "generated 4x4 rooms";
    }
    return b;
  }();
  return s;
}

// Raw Embree: incoherent rays from random free-cell points at 1.0-1.5 m in random directions,
// one thread (report per-core rate), the same query the tracer issues.
void BM_RawIntersect1(benchmark::State& state) {
  const BenchScene& b = bench_scene();
  RTCScene rtc = wdt::detail::embree_scene(b.scene);
  wdt::Rng rng(wdt::derive_seed({"rf_bench", "raw"}));
  std::vector<std::pair<wdt::Vec3, wdt::Vec3>> rays(1 << 16);
  std::vector<wdt::GridIndex> free;
  for (std::size_t i = 0; i < b.grid.spec().size(); ++i)
    if (b.grid.cells().data()[i] == wdt::CellState::kFree) free.push_back(b.grid.spec().unlinear(i));
  for (auto& [o, d] : rays) {
    const wdt::Vec2 c = b.grid.spec().center(free[rng.below(free.size())]);
    o = wdt::Vec3(c.x(), c.y(), rng.uniform(1.0, 1.5));
    const double z = rng.uniform(-1.0, 1.0), phi = rng.uniform(0.0, 2.0 * wdt::kPi);
    const double r = std::sqrt(1.0 - z * z);
    d = wdt::Vec3(r * std::cos(phi), r * std::sin(phi), z);
  }
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const auto& [o, d] = rays[i++ & (rays.size() - 1)];
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh = wdt::detail::make_ray_hit(o, d, 0.0f, 1e30f);
    rtcIntersect1(rtc, &ctx, &rh);
    hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID ? 1 : 0;
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetLabel(b.name);
}
BENCHMARK(BM_RawIntersect1);

// A full field: depth 3 + diffraction, default settings, on `threads` threads. Reports the
// tracer's Embree queries per second (rays_per_s, all threads; rays_per_s_per_thread) and the
// time per field. Second argument: 0 = defaults (UTD, reflection + diffraction paths), 1 = the
// former diffraction model (knife edge in the shadow only, no reflection + diffraction), the
// baseline of the UTD's cost in the same run. Third: 1 = TracerConfig::tabulated_coefficients.
void BM_FullField(benchmark::State& state) {
  const BenchScene& b = bench_scene();
  const auto threads = static_cast<std::size_t>(state.range(0));
  wdt::ThreadPool pool(threads);
  wdt::TracerConfig cfg;
  if (state.range(1) == 1) {
    cfg.diffraction_model = wdt::DiffractionModel::kKnifeEdge;
    cfg.reflection_diffraction = false;
  }
  cfg.tabulated_coefficients = state.range(2) == 1;
  const wdt::Tracer tracer(b.scene, cfg);
  wdt::TraceCounters counters;
  std::size_t fields = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    wdt::WirelessField f = wdt::trace_field(tracer, b.grid, b.tx, b.rx_z, pool, nullptr, &counters);
    benchmark::DoNotOptimize(f.channels().data());
    ++fields;
  }
  const double cpu_s = process_cpu_s() - cpu0;
  const double rays = static_cast<double>(counters.sbr_rays + counters.check_rays);
  state.counters["rays_per_s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
  state.counters["rays_per_s_per_thread"] =
      benchmark::Counter(rays / static_cast<double>(threads), benchmark::Counter::kIsRate);
  // Per CPU second of all threads: comparable with BM_RawIntersect1's items_per_second (one
  // thread, CPU time) even when other jobs share the cores.
  state.counters["rays_per_cpu_s"] = rays / cpu_s;
  state.counters["cpu_ms_per_field"] = 1e3 * cpu_s / static_cast<double>(fields);
  state.counters["rays_per_field"] = rays / static_cast<double>(fields);
  state.counters["sbr_share"] = static_cast<double>(counters.sbr_rays) / rays;
  state.counters["cells"] = static_cast<double>(b.grid.free_count());
  state.SetLabel(b.name);
}
// Building a Tracer for the scene (planar faces, wedge edges, the SBR's coefficient-bound
// tables): paid once per field by trace_field(scene, ...), so it belongs in the field's cost.
void BM_TracerBuild(benchmark::State& state) {
  const BenchScene& b = bench_scene();
  for (auto _ : state) {
    const wdt::Tracer tracer(b.scene, wdt::TracerConfig{});
    benchmark::DoNotOptimize(tracer.faces().data());
  }
  state.SetLabel(b.name);
}
BENCHMARK(BM_TracerBuild)->Unit(benchmark::kMillisecond);

// One coefficient table of the approximate mode (TracerConfig::tabulated_coefficients), the
// costliest: the drywall partition's stack R (three layers). Built once per process and material.
void BM_CoefficientTableBuild(benchmark::State& state) {
  const wdt::Assembly as = wdt::material_assembly(wdt::Material::kDrywallPartition, 28e9);
  for (auto _ : state) {
    const wdt::CoefficientTable t(
        [&](double theta) { return wdt::stack_reflection(as.layers, theta, 28e9); });
    benchmark::DoNotOptimize(t.exact_cells());
  }
}
BENCHMARK(BM_CoefficientTableBuild)->Unit(benchmark::kMillisecond);

BENCHMARK(BM_FullField)
    ->ArgNames({"threads", "knife_edge", "tabulated"})
    ->Args({1, 0, 0})
    ->Args({1, 0, 1})
    ->Args({2, 0, 0})
    ->Args({2, 0, 1})
    ->Args({2, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
