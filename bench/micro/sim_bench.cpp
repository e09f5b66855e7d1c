// Simulator throughput per core (one thread): the wireless-only primitive step, the step with
// OctoMap mapping (depth fan + insertion + incremental 2 x 96 x 96 projection) and the decision
// step, on the sim tests' box room (tests/sim/sim_test_util.hpp) with a hand-made LOS field.
// items_per_second = env steps per second (primitive or decision steps as named).
#include <benchmark/benchmark.h>

#include "sim/sim_test_util.hpp"
#include "wdt/sim/vec_env.hpp"

namespace {

std::vector<wdt::Task> tasks() {
  auto plan = wdt::test::box_room_plan();
  const wdt::Vec2 tx = plan->spec.targets[0].position;
  auto field = wdt::test::make_field(*plan, [&](const wdt::Vec2& p) { return wdt::test::los_channel(p, tx); });
  return {wdt::test::make_task(plan, field, 0)};
}

std::vector<std::int32_t> action_table(std::size_t n) {
  wdt::Rng rng(1);
  std::vector<std::int32_t> a(n);
  // Mostly forward, as a navigating policy: F 60 %, L 20 %, R 20 %.
  for (auto& x : a) {
    const auto r = rng.below(10);
    x = r < 6 ? 0 : (r < 8 ? 1 : 2);
  }
  return a;
}

void run_primitive(benchmark::State& state, bool mapping) {
  wdt::SimConfig cfg;
  cfg.mapping = mapping;
  const int n = static_cast<int>(state.range(0));
  wdt::VecEnv env(tasks(), n, cfg, 7, 1);
  const auto table = action_table(1 << 16);
  std::size_t at = 0;
  for (auto _ : state) {
    if (at + static_cast<std::size_t>(n) > table.size()) at = 0;
    env.step(table.data() + at);
    at += static_cast<std::size_t>(n);
    benchmark::DoNotOptimize(env.reward());
  }
  state.SetItemsProcessed(state.iterations() * n);
}

void BM_StepWireless(benchmark::State& state) { run_primitive(state, false); }
void BM_StepMapping(benchmark::State& state) { run_primitive(state, true); }

void BM_StepDecision(benchmark::State& state) {
  wdt::SimConfig cfg;
  cfg.mapping = state.range(1) != 0;
  const int n = static_cast<int>(state.range(0));
  wdt::VecEnv env(tasks(), n, cfg, 7, 1);
  wdt::Rng rng(2);
  std::vector<float> h(1 << 14);
  for (auto& x : h) x = static_cast<float>(rng.uniform(-wdt::kPi, wdt::kPi));
  std::size_t at = 0;
  std::int64_t primitives = 0;
  for (auto _ : state) {
    if (at + static_cast<std::size_t>(n) > h.size()) at = 0;
    env.step_heading(h.data() + at);
    at += static_cast<std::size_t>(n);
    for (int i = 0; i < n; ++i) primitives += static_cast<std::int64_t>(env.reward()[i * wdt::kRewardColumns + wdt::kRewPrimitives]);
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["primitives_per_decision"] =
      static_cast<double>(primitives) / static_cast<double>(state.iterations() * n);
}

}  // namespace

BENCHMARK(BM_StepWireless)->Arg(256);
BENCHMARK(BM_StepMapping)->Arg(16);
BENCHMARK(BM_StepDecision)->Args({64, 0})->Args({16, 1});
BENCHMARK_MAIN();
