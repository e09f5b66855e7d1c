// VecEnv: bit-identical trajectories for 1 and 2 threads, auto-reset, layout, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "sim/sim_test_util.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/sim/vec_env.hpp"

namespace wdt {
namespace {

std::vector<Task> room_tasks() {
  auto plan = test::box_room_plan();
  plan->spec.targets.push_back(Target{2, Vec2(3.4, 2.4), TargetCategory::kLos});
  std::vector<Task> tasks;
  for (int t = 0; t < 2; ++t) {
    const Vec2 tx = plan->spec.targets[static_cast<std::size_t>(t)].position;
    auto field = test::make_field(*plan, [&](const Vec2& p) { return test::los_channel(p, tx); });
    tasks.push_back(test::make_task(plan, field, t));
  }
  return tasks;
}

/// Runs a fixed random action sequence and hashes every output array after every step.
std::uint64_t rollout_hash(std::size_t threads, bool mapping, bool decisions, int steps) {
  SimConfig cfg;
  cfg.mapping = mapping;
  cfg.horizon = 40;  // forces auto-resets
  VecEnv env(room_tasks(), 5, cfg, 99, threads);
  const auto n = static_cast<std::size_t>(env.num_envs());
  Rng rng(3);
  std::uint64_t h = 0;
  auto mix = [&](const void* p, std::size_t bytes) { h = hash64(p, bytes, h); };
  std::vector<std::int32_t> actions(n);
  std::vector<float> headings(n);
  for (int s = 0; s < steps; ++s) {
    if (decisions) {
      for (auto& a : headings) a = static_cast<float>(rng.uniform(-kPi, kPi));
      env.step_heading(headings.data());
    } else {
      for (auto& a : actions) a = static_cast<std::int32_t>(rng.below(3));
      env.step(actions.data());
    }
    mix(env.wireless(), n * 15 * 4);
    mix(env.mask(), n * 5 * 4);
    mix(env.total_snr(), n * 4);
    mix(env.pose(), n * 3 * 4);
    mix(env.prev(), n * 2 * 4);
    mix(env.reward(), n * kRewardColumns * 4);
    mix(env.done(), n);
    mix(env.episode_steps(), n * 4);
    mix(env.task_index(), n * 4);
    if (mapping) mix(env.map(), n * 2 * static_cast<std::size_t>(env.map_size() * env.map_size()) * 4);
  }
  return h;
}

TEST(VecEnvTest, BitIdenticalForOneAndTwoThreads) {
  EXPECT_EQ(rollout_hash(1, false, false, 300), rollout_hash(2, false, false, 300));
  EXPECT_EQ(rollout_hash(1, true, false, 60), rollout_hash(2, true, false, 60));
  EXPECT_EQ(rollout_hash(1, false, true, 40), rollout_hash(2, false, true, 40));
  // And the hash does depend on the actions (the comparison above can fail).
  EXPECT_NE(rollout_hash(1, false, false, 300), rollout_hash(1, false, true, 40));
}

TEST(VecEnvTest, AutoResetAndStats) {
  SimConfig cfg;
  cfg.horizon = 7;
  VecEnv env(room_tasks(), 3, cfg, 5, 1);
  std::vector<std::int32_t> turn(3, 1);  // turning never succeeds
  for (int s = 1; s <= 14; ++s) {
    env.step(turn.data());
    for (int i = 0; i < 3; ++i) {
      const bool end = s % 7 == 0;
      ASSERT_EQ(env.done()[i], end ? 1 : 0) << s;
      ASSERT_EQ(env.truncated()[i], end ? 1 : 0);
      if (end) {
        EXPECT_EQ(env.episode_steps()[i], 7);
        EXPECT_EQ(env.episode_success()[i], 0);
        EXPECT_EQ(env.episode_index()[i], s / 7);
        // Observation rows already show the next episode's start: pose back at the origin.
        EXPECT_EQ(env.pose()[3 * i], 0.0f);
        EXPECT_EQ(env.pose()[3 * i + 2], 0.0f);
        EXPECT_EQ(env.prev()[2 * i], -1.0f);
        EXPECT_EQ(env.world(i).steps(), 0);
      } else {
        EXPECT_EQ(env.prev()[2 * i], 1.0f);
        EXPECT_EQ(env.reward()[i * kRewardColumns + kRewPrimitives], 1.0f);
      }
    }
  }
  // The same seed gives the same episodes after reset(); the task choice follows the documented rule.
  for (int i = 0; i < 3; ++i) {
    Rng pick(derive_seed({std::uint64_t{5}, i, std::int64_t{2}, "task"}));
    EXPECT_EQ(env.task_index()[i], static_cast<std::int32_t>(pick.below(2)));
  }
}

TEST(VecEnvTest, WirelessRowsAreTheWorldsObservation) {
  VecEnv env(room_tasks(), 2, SimConfig{}, 11, 1);
  for (int i = 0; i < 2; ++i) {
    const WirelessObservation& o = env.world(i).wireless();
    EXPECT_EQ(0, std::memcmp(env.wireless() + 15 * i, o.features.data(), 15 * sizeof(float)));
    EXPECT_EQ(env.mask()[5 * i], 1.0f);
    EXPECT_EQ(env.total_snr()[i], o.total_snr_db);
  }
}

TEST(VecEnvTest, RandomStartsDrawFarCellsAndTurnStepHeadings) {
  SimConfig cfg;
  cfg.horizon = 3;  // an episode ends every 3 primitives: many starts
  const double min_m = 1.0;
  VecEnv env(room_tasks(), 4, cfg, 21, 2);
  // Off by default: every episode at the plan's start.
  const Pose2 plan_start = env.tasks()[0].plan->spec.start;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(env.world(i).true_pose().x, plan_start.x);
  env.set_random_starts(min_m);
  env.reset();
  std::vector<std::int32_t> turn(4, 1);
  std::set<std::pair<double, double>> seen;
  for (int s = 0; s < 60; ++s) {
    for (int i = 0; i < 4; ++i) {
      const World& w = env.world(i);
      if (w.steps() != 0) continue;  // only a fresh episode's pose is its start
      const Pose2 p = w.true_pose();
      const Task& task = env.tasks()[static_cast<std::size_t>(env.task_index()[i])];
      const TaskGeometry geo = *make_task_geometry(*task.plan, task.target_index);
      const GridIndex c = geo.geodesic.spec().cell_of(p.position());
      // The centre of a reachable cell at least min_m from the target, facing a turn-step heading.
      EXPECT_GE(geo.geodesic(c), min_m);
      EXPECT_TRUE(std::isfinite(geo.geodesic(c)));
      EXPECT_NEAR((p.position() - geo.geodesic.spec().center(c)).norm(), 0.0, 1e-9);
      const double k = p.phi / cfg.steps.turn;
      EXPECT_NEAR(k, std::round(k), 1e-9);
      // The estimate starts at the true start, and the pose rows are relative to it.
      EXPECT_EQ(w.estimated_pose().x, p.x);
      EXPECT_EQ(env.pose()[3 * i], 0.0f);
      seen.insert({p.x, p.y});
    }
    env.step(turn.data());
  }
  EXPECT_GT(seen.size(), 20u);  // starts spread over the room, not one pose
  // The same seed draws the same starts; reset_env keeps the plan's start.
  VecEnv again(room_tasks(), 4, cfg, 21, 1);
  again.set_random_starts(min_m);
  again.reset();
  env.reset();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(again.world(i).true_pose().x, env.world(i).true_pose().x);
  env.reset_env(0, 0, 7);
  EXPECT_EQ(env.world(0).true_pose().x, plan_start.x);
  EXPECT_EQ(env.world(0).true_pose().y, plan_start.y);
  // Bad distances and distances no cell reaches name the option.
  const auto message = [&env](double m) {
    try {
      env.set_random_starts(m);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(-1.0).find("vec_env.random_starts"), std::string::npos);
  EXPECT_NE(message(std::numeric_limits<double>::quiet_NaN()).find("vec_env.random_starts"),
            std::string::npos);
  EXPECT_NE(message(1e6).find("no free cell"), std::string::npos);
  EXPECT_EQ(env.random_starts(), min_m);  // a refused setting changes nothing
}

TEST(VecEnvTest, BadInputThrows) {
  EXPECT_THROW(VecEnv({}, 2, SimConfig{}, 1), Error);
  EXPECT_THROW(VecEnv(room_tasks(), 0, SimConfig{}, 1), Error);
  VecEnv env(room_tasks(), 2, SimConfig{}, 1);
  const std::int32_t bad[2] = {0, 3};
  EXPECT_THROW(env.step(bad), Error);
  const float nan[2] = {0.0f, std::numeric_limits<float>::quiet_NaN()};
  EXPECT_THROW(env.step_heading(nan), Error);
  SimConfig c;
  c.actuation.forward = -1.0;
  EXPECT_THROW(World{c}, Error);
}

}  // namespace
}  // namespace wdt
