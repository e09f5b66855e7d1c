// World: actuation noise, odometry drift, collisions, sign convention, wireless observation and
// reward ingredients against closed forms / hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/sim_test_util.hpp"
#include "wdt/core/error.hpp"
#include "wdt/sim/world.hpp"

namespace wdt {
namespace {

struct Stats {
  double mean = 0, var = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.var += (x - s.mean) * (x - s.mean);
  s.var /= static_cast<double>(v.size() - 1);
  return s;
}

class OpenFloor : public ::testing::Test {
 protected:
  // 40 x 40 m free floor, start in the middle facing +x, target far away.
  void SetUp() override {
    plan = test::open_plan(160, 160, Pose2{20.125, 20.125, 0.0}, Vec2(2.0, 2.0));
    field = test::make_field(*plan, [](const Vec2& p) { return test::los_channel(p, Vec2(2.0, 2.0)); });
    geometry = make_task_geometry(*plan, 0);
  }
  std::shared_ptr<FloorPlan> plan;
  std::shared_ptr<WirelessField> field;
  std::shared_ptr<const TaskGeometry> geometry;
};

TEST(Localizer, ReplacesTheEstimateUntilReset) {
  // The scene tests' room (a real scene: the depth fan is cast), start (0.6, 0.6) facing north.
  auto plan = test::room_plan();
  auto field = test::make_field(*plan, [](const Vec2& p) { return test::los_channel(p, Vec2(3.4, 2.4)); });
  SimConfig cfg = test::noiseless();
  cfg.mapping = true;
  World w(cfg);
  w.reset(test::make_task(plan, field));
  const Pose2 start = w.estimated_pose();
  int calls = 0;
  // A localizer that moves the belief 0.1 m along +x on every fan, and checks it is handed the
  // fan the world just cast.
  w.set_localizer([&](const Pose2& estimate, const DepthScan& scan) {
    ++calls;
    EXPECT_EQ(&scan, &w.depth_scan());
    EXPECT_EQ(scan.size(), 64u);
    return Pose2{estimate.x + 0.1, estimate.y, estimate.phi};
  });
  w.step(Action::kForward);
  w.step(Action::kLeft);
  EXPECT_EQ(calls, 2);
  EXPECT_NEAR(w.estimated_pose().x, start.x + 0.2, 1e-9);
  EXPECT_NEAR(w.estimated_pose().y, start.y + 0.25, 1e-9);
  EXPECT_NEAR(w.true_pose().x, start.x, 1e-9);  // the truth does not move with the belief
  // A new episode starts without it: the world's own scan matcher again (SimConfig::localize),
  // which leaves the exact noise-free estimate where it is.
  w.reset(test::make_task(plan, field));
  w.step(Action::kForward);
  EXPECT_EQ(calls, 2);
  EXPECT_NEAR(w.estimated_pose().x, start.x, 1e-9);
}

/// The estimate at the end of a scripted walk in the scene tests' room: turns on the spot (each
/// adds heading noise twice, actuation and odometry) and forwards. Returns (true, estimate).
std::pair<Pose2, Pose2> scripted_walk(SimConfig cfg, std::uint64_t seed, bool own_identity_localizer = false) {
  static const auto plan = test::room_plan();
  static const auto field = test::make_field(*plan, [](const Vec2& p) { return test::los_channel(p, Vec2(3.4, 2.4)); });
  cfg.mapping = true;
  World w(cfg);
  w.reset(test::make_task(plan, field, 0, seed));
  if (own_identity_localizer) w.set_localizer([](const Pose2& estimate, const DepthScan&) { return estimate; });
  const char* script = "LLLLLLFFRRRRRRRRRFFLLLLLLLLLLLLFRRRRRRRRRRRRFFLLLLLLLLLRRRRRRRRRLLLLLLLLL";
  for (int rep = 0; rep < 2; ++rep)
    for (const char* c = script; *c != 0 && !w.done(); ++c)
      w.step(*c == 'F' ? Action::kForward : (*c == 'L' ? Action::kLeft : Action::kRight));
  return {w.true_pose(), w.estimated_pose()};
}

TEST(Localizer, TheWorldsScanMatcherKeepsTheHeadingNearerTheTruthThanDeadReckoning) {
  // The same noise in both runs (the streams are the task's): the truth is identical, only the
  // estimate differs. Over 12 seeds of ~150 actions, mostly turns on the spot.
  SimConfig localized;  // the default: SimConfig::localize
  ASSERT_TRUE(localized.localize);
  SimConfig dead = localized;
  dead.localize = false;
  double err_localized = 0.0, err_dead = 0.0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const auto [truth_l, est_l] = scripted_walk(localized, seed);
    const auto [truth_d, est_d] = scripted_walk(dead, seed);
    EXPECT_EQ(truth_l.x, truth_d.x);
    EXPECT_EQ(truth_l.phi, truth_d.phi);
    err_localized += std::abs(angle_diff(est_l.phi, truth_l.phi)) / 12.0;
    err_dead += std::abs(angle_diff(est_d.phi, truth_d.phi)) / 12.0;
  }
  EXPECT_GT(err_dead, deg2rad(8.0));  // dead reckoning drifts (~2 deg per action, random walk)
  EXPECT_LT(err_localized, 0.5 * err_dead);
}

TEST(Localizer, ANavigatorsOwnReplacesTheWorlds) {
  // A localizer installed after reset() replaces the world's scan matcher: one that keeps the
  // odometry estimate gives exactly the dead-reckoning run.
  SimConfig dead;
  dead.localize = false;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Pose2 own = scripted_walk(SimConfig{}, seed, /*own_identity_localizer=*/true).second;
    const Pose2 reckoned = scripted_walk(dead, seed).second;
    EXPECT_EQ(own.x, reckoned.x);
    EXPECT_EQ(own.y, reckoned.y);
    EXPECT_EQ(own.phi, reckoned.phi);
  }
}

TEST_F(OpenFloor, ActuationNoiseStatistics) {
  SimConfig cfg = test::noiseless();
  cfg.actuation = MotionNoise{0.025, 0.015, deg2rad(1.5)};
  World w(cfg);
  std::vector<double> fwd, lat, dh, turn;
  const int n = 4000;
  for (int s = 0; s < n; ++s) {
    w.reset(test::make_task(plan, field, 0, static_cast<std::uint64_t>(s)), geometry);
    const Pose2 p0 = w.true_pose();
    w.step(Action::kForward);
    const Pose2 p1 = w.true_pose();
    const Vec2 d = p1.position() - p0.position();
    fwd.push_back(d.x() * std::cos(p0.phi) + d.y() * std::sin(p0.phi));
    lat.push_back(-d.x() * std::sin(p0.phi) + d.y() * std::cos(p0.phi));
    dh.push_back(angle_diff(p1.phi, p0.phi));
    w.step(Action::kLeft);
    turn.push_back(angle_diff(w.true_pose().phi, p1.phi));
  }
  const Stats f = stats(fwd), l = stats(lat), h = stats(dh), t = stats(turn);
  // Means within 4 standard errors; deviations within 5 % (sampling sd of sd is ~1.1 % here).
  EXPECT_NEAR(f.mean, 0.25, 4 * 0.025 / std::sqrt(n));
  EXPECT_NEAR(l.mean, 0.0, 4 * 0.015 / std::sqrt(n));
  EXPECT_NEAR(h.mean, 0.0, 4 * deg2rad(1.5) / std::sqrt(n));
  EXPECT_NEAR(t.mean, deg2rad(10.0), 4 * deg2rad(1.5) / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(f.var), 0.025, 0.05 * 0.025);
  EXPECT_NEAR(std::sqrt(l.var), 0.015, 0.05 * 0.015);
  EXPECT_NEAR(std::sqrt(h.var), deg2rad(1.5), 0.05 * deg2rad(1.5));
  EXPECT_NEAR(std::sqrt(t.var), deg2rad(1.5), 0.05 * deg2rad(1.5));
}

TEST_F(OpenFloor, ZeroNoiseIsExactAndLeftIsCounterClockwise) {
  World w(test::noiseless());
  w.reset(test::make_task(plan, field), geometry);
  Pose2 expect = plan->spec.start;
  const std::vector<Action> script = {Action::kLeft, Action::kForward, Action::kForward,
                                      Action::kRight, Action::kRight, Action::kForward};
  for (Action a : script) {
    w.step(a);
    expect = apply_action(expect, a, ActionSteps{});
    EXPECT_DOUBLE_EQ(w.true_pose().x, expect.x);
    EXPECT_DOUBLE_EQ(w.true_pose().y, expect.y);
    EXPECT_DOUBLE_EQ(w.true_pose().phi, expect.phi);
    EXPECT_DOUBLE_EQ(w.estimated_pose().x, expect.x);
    EXPECT_DOUBLE_EQ(w.estimated_pose().phi, expect.phi);
  }
  // L = +10 deg: after L, F from heading 0 moved the robot toward +y (north).
  World v(test::noiseless());
  v.reset(test::make_task(plan, field), geometry);
  v.step(Action::kLeft);
  EXPECT_NEAR(v.true_pose().phi, deg2rad(10.0), 1e-15);
  v.step(Action::kForward);
  EXPECT_GT(v.true_pose().y, plan->spec.start.y + 0.04);
  EXPECT_NEAR(v.true_pose().y - plan->spec.start.y, 0.25 * std::sin(deg2rad(10.0)), 1e-12);
  // Relative pose from the start: x ahead, y left.
  const Pose2 rel = v.estimated_pose_from_start();
  EXPECT_NEAR(rel.x, 0.25 * std::cos(deg2rad(10.0)), 1e-12);
  EXPECT_NEAR(rel.y, 0.25 * std::sin(deg2rad(10.0)), 1e-12);
  EXPECT_NEAR(rel.phi, deg2rad(10.0), 1e-12);
}

// Odometry noise alone (actuation exact): the estimate's error is a sum of independent draws, so
// its variance is n sigma^2 after n steps (forward error along x, heading error after n turns).
TEST_F(OpenFloor, OdometryDriftVarianceGrowsLinearly) {
  SimConfig cfg = test::noiseless();
  cfg.odometry = MotionNoise{0.03, 0.0, 0.0};
  World w(cfg);
  const int episodes = 3000;
  for (int n : {4, 16}) {
    std::vector<double> ex;
    for (int s = 0; s < episodes; ++s) {
      w.reset(test::make_task(plan, field, 0, static_cast<std::uint64_t>(s)), geometry);
      for (int k = 0; k < n; ++k) w.step(Action::kForward);
      ex.push_back(w.estimated_pose().x - w.true_pose().x);
      ASSERT_DOUBLE_EQ(w.true_pose().x, plan->spec.start.x + 0.25 * n);
    }
    const Stats st = stats(ex);
    EXPECT_NEAR(st.mean, 0.0, 4 * 0.03 * std::sqrt(n / static_cast<double>(episodes)));
    EXPECT_NEAR(st.var / (n * 0.03 * 0.03), 1.0, 0.08) << "n = " << n;
  }
  cfg.odometry = MotionNoise{0.0, 0.0, deg2rad(2.0)};
  World v(cfg);
  for (int n : {5, 20}) {
    std::vector<double> eh;
    for (int s = 0; s < episodes; ++s) {
      v.reset(test::make_task(plan, field, 0, static_cast<std::uint64_t>(s)), geometry);
      for (int k = 0; k < n; ++k) v.step(k % 2 ? Action::kLeft : Action::kRight);
      eh.push_back(angle_diff(v.estimated_pose().phi, v.true_pose().phi));
    }
    EXPECT_NEAR(stats(eh).var / (n * deg2rad(2.0) * deg2rad(2.0)), 1.0, 0.08) << "n = " << n;
  }
}

TEST(WorldCollision, BlockedForwardLeavesPoseUnchanged) {
  auto plan = test::room_plan();
  // Facing the west wall from the first free cell: the move would end in the inflated wall cell.
  plan->spec.start = Pose2{0.375, 1.375, kPi};
  auto field = test::make_field(*plan, [&](const Vec2& p) { return test::los_channel(p, plan->spec.targets[0].position); });
  World w(SimConfig{});  // default noise on: the collision must still leave everything in place
  w.reset(test::make_task(plan, field, 0, 7));
  const Pose2 t0 = w.true_pose(), e0 = w.estimated_pose();
  const StepResult r = w.step(Action::kForward);
  EXPECT_TRUE(w.collided());
  EXPECT_EQ(r.reward[kRewCollision], 1.0f);
  EXPECT_EQ(r.reward[kRewDistEuclid], 0.0f);
  EXPECT_EQ(w.true_pose().x, t0.x);
  EXPECT_EQ(w.true_pose().y, t0.y);
  EXPECT_EQ(w.true_pose().phi, t0.phi);
  EXPECT_EQ(w.estimated_pose().x, e0.x);
  EXPECT_EQ(w.estimated_pose().phi, e0.phi);
  EXPECT_EQ(w.steps(), 1);
  // Turning away and moving works again.
  for (int i = 0; i < 18; ++i) w.step(Action::kLeft);
  w.step(Action::kForward);
  EXPECT_FALSE(w.collided());
  EXPECT_GT(w.true_pose().x, t0.x + 0.1);
}

TEST(WorldWireless, ObservationFrameNoiseAndOutage) {
  auto plan = test::open_plan(40, 40, Pose2{5.125, 5.125, deg2rad(30.0)}, Vec2(1.0, 1.0));
  auto field = test::make_field(*plan, [](const Vec2&) {
    Channel c;
    c.n_paths = 2;
    c.outage = false;
    c.link_state = LinkState::kLos;
    c.paths[0] = Path{30.0f, static_cast<float>(deg2rad(90.0)), 0.5f, 0, 0, 0, 0, 0, 0, 0, {0, 0}};
    c.paths[1] = Path{20.0f, static_cast<float>(deg2rad(-170.0)), -1.0f, 0, 0, 2, 2, 0, 0, 0, {0, 0}};
    c.total_snr_db = 30.5f;
    return c;
  });
  SimConfig cfg = test::noiseless();
  World w(cfg);
  w.reset(test::make_task(plan, field));
  const WirelessObservation& o = w.wireless();
  EXPECT_FALSE(o.outage);
  EXPECT_NEAR(o.features[0], deg2rad(60.0), 1e-6);            // 90 - 30
  EXPECT_NEAR(o.features[1], deg2rad(160.0), 1e-6);           // -170 - 30 wrapped
  EXPECT_NEAR(o.features[5], 0.5, 1e-6);
  EXPECT_NEAR(o.features[6], -1.0, 1e-6);
  EXPECT_EQ(o.features[10], 30.0f);
  EXPECT_EQ(o.features[11], 20.0f);
  EXPECT_EQ(o.features[2], 0.0f);
  EXPECT_EQ(o.mask[0], 1.0f);
  EXPECT_EQ(o.mask[1], 1.0f);
  EXPECT_EQ(o.mask[2], 0.0f);
  EXPECT_EQ(o.total_snr_db, 30.5f);

  // Noise: SNR 1 dB, LOS angles 2 deg, NLOS angles 4 deg.
  Rng rng(5);
  std::vector<double> snr, los, nlos;
  for (int i = 0; i < 20000; ++i) {
    const WirelessObservation n = observe_wireless(*field, Pose2{5.125, 5.125, 0.0}, WirelessNoise{}, rng);
    snr.push_back(n.features[10] - 30.0);
    los.push_back(angle_diff(n.features[0], deg2rad(90.0)));
    nlos.push_back(angle_diff(n.features[1], deg2rad(-170.0)));
  }
  EXPECT_NEAR(std::sqrt(stats(snr).var), 1.0, 0.03);
  EXPECT_NEAR(std::sqrt(stats(los).var), deg2rad(2.0), 0.03 * deg2rad(2.0));
  EXPECT_NEAR(std::sqrt(stats(nlos).var), deg2rad(4.0), 0.03 * deg2rad(4.0));

  // Outside the traced cells: outage.
  const WirelessObservation out = observe_wireless(*field, Pose2{-3.0, 1.0, 0.0}, WirelessNoise{}, rng);
  EXPECT_TRUE(out.outage);
  EXPECT_EQ(out.mask[0], 0.0f);
  EXPECT_EQ(out.total_snr_db, -100.0f);
}

// Scripted 3-step episode, noise off: F, L, F on an open floor whose link state is 0 for x < 2 m,
// 1 for 2 <= x < 3 m, 2 beyond; strongest AoA pi/2 everywhere; SNR ascent pi/4 everywhere.
TEST(WorldReward, ScriptedEpisodeMatchesHandValues) {
  auto plan = test::open_plan(40, 20, Pose2{1.625, 1.125, 0.0}, Vec2(5.125, 1.125));
  auto field = test::make_field(*plan, [](const Vec2& p) {
    Channel c;
    c.n_paths = 1;
    c.outage = false;
    c.link_state = p.x() < 2.0 ? LinkState::kLos : (p.x() < 3.0 ? LinkState::kNlos1 : LinkState::kNlos2);
    c.paths[0].aoa = static_cast<float>(kPi / 2);
    c.paths[0].snr_db = 20.0f;
    c.total_snr_db = 20.0f;
    return c;
  });
  std::fill(field->ascent().begin(), field->ascent().end(), static_cast<float>(kPi / 4));
  World w(test::noiseless());
  w.reset(test::make_task(plan, field));
  const double ten = deg2rad(10.0);

  StepResult r = w.step(Action::kForward);  // (1.625,1.125) -> (1.875,1.125)
  EXPECT_NEAR(r.reward[kRewDistEuclid], 0.25, 1e-6);
  EXPECT_NEAR(r.reward[kRewDistGeodesic], 0.25, 1e-6);   // 14 -> 13 cells
  EXPECT_EQ(r.reward[kRewLinkIncrease], 0.0f);
  EXPECT_NEAR(r.reward[kRewAoaError], (kPi / 2) * (kPi / 2), 1e-6);
  EXPECT_EQ(r.reward[kRewAoaMask], 1.0f);
  EXPECT_NEAR(r.reward[kRewAscentError], (kPi / 4) * (kPi / 4), 1e-6);
  EXPECT_EQ(r.reward[kRewAscentMask], 1.0f);
  EXPECT_EQ(r.reward[kRewSuccess], 0.0f);
  EXPECT_EQ(r.reward[kRewCollision], 0.0f);
  EXPECT_EQ(r.reward[kRewPrimitives], 1.0f);
  EXPECT_EQ(r.reward[kRewLinkState], 0.0f);

  r = w.step(Action::kLeft);  // Omega_hat = heading after the turn, 10 deg
  EXPECT_EQ(r.reward[kRewDistEuclid], 0.0f);
  EXPECT_EQ(r.reward[kRewDistGeodesic], 0.0f);
  EXPECT_NEAR(r.reward[kRewAoaError], (kPi / 2 - ten) * (kPi / 2 - ten), 1e-6);
  EXPECT_NEAR(r.reward[kRewAscentError], (kPi / 4 - ten) * (kPi / 4 - ten), 1e-6);

  r = w.step(Action::kForward);  // -> (1.875 + 0.25 cos 10, 1.125 + 0.25 sin 10), into 1-NLOS
  const Vec2 p(1.875 + 0.25 * std::cos(ten), 1.125 + 0.25 * std::sin(ten));
  EXPECT_NEAR(r.reward[kRewDistEuclid], 3.25 - (Vec2(5.125, 1.125) - p).norm(), 1e-6);
  EXPECT_NEAR(r.reward[kRewDistGeodesic], 0.25, 1e-6);   // cell ix 7 -> 8, same row
  EXPECT_EQ(r.reward[kRewLinkIncrease], 1.0f);           // 0 -> 1
  EXPECT_NEAR(r.reward[kRewAoaError], (kPi / 2 - ten) * (kPi / 2 - ten), 1e-6);  // AoA at t (LOS)
  EXPECT_EQ(r.reward[kRewAoaMask], 1.0f);
  EXPECT_EQ(r.reward[kRewLinkState], 1.0f);

  // Walk on into 2+-NLOS: there the AoA mask is 0 for the next step.
  while (w.link_state() != 2) w.step(Action::kForward);
  r = w.step(Action::kForward);
  EXPECT_EQ(r.reward[kRewAoaMask], 0.0f);
  EXPECT_EQ(r.reward[kRewAoaError], 0.0f);
}

TEST(WorldEpisode, SuccessAndHorizon) {
  auto plan = test::open_plan(40, 20, Pose2{1.125, 1.125, 0.0}, Vec2(2.625, 1.125));
  auto field = test::make_field(*plan, [&](const Vec2& q) { return test::los_channel(q, Vec2(2.625, 1.125)); });
  World w(test::noiseless());
  w.reset(test::make_task(plan, field));
  // 1.5 m away, 0.5 m radius: success after exactly 4 forwards (distance 0.5).
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(w.step(Action::kForward).success);
  const StepResult r = w.step(Action::kForward);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.reward[kRewSuccess], 1.0f);
  EXPECT_TRUE(w.done());
  EXPECT_THROW(w.step(Action::kForward), Error);

  SimConfig cfg = test::noiseless();
  cfg.horizon = 5;
  World h(cfg);
  h.reset(test::make_task(plan, field));
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(h.step(Action::kLeft).done());
  const StepResult t = h.step(Action::kLeft);
  EXPECT_TRUE(t.truncated);
  EXPECT_FALSE(t.success);
}

TEST(WorldDecision, WalksAlongTheHeadingToTheSubgoal) {
  auto plan = test::open_plan(80, 80, Pose2{10.125, 10.125, 0.0}, Vec2(1.0, 1.0));
  auto field = test::make_field(*plan, [](const Vec2& q) { return test::los_channel(q, Vec2(1.0, 1.0)); });
  SimConfig cfg = test::noiseless();
  cfg.mapping = false;  // the straight walk (with a map: tests/sim/decision_executor_test.cpp)
  World w(cfg);
  w.reset(test::make_task(plan, field));
  // 90 deg left: 9 turns, then 4 forwards reach the subgoal 1 m north.
  StepResult r = w.step_heading(kPi / 2);
  EXPECT_EQ(r.reward[kRewPrimitives], 12.0f);  // capped at k = 12: 9 turns + 3 forwards
  EXPECT_NEAR(w.true_pose().y, 10.125 + 0.75, 1e-9);
  r = w.step_heading(0.0);                     // the remaining... a fresh 1 m subgoal ahead
  EXPECT_EQ(r.reward[kRewPrimitives], 4.0f);
  EXPECT_NEAR(w.true_pose().y, 10.125 + 1.75, 1e-9);
  EXPECT_NEAR(w.true_pose().x, 10.125, 1e-9);
  EXPECT_NEAR(r.reward[kRewDistEuclid],
              (Vec2(10.125, 10.875) - Vec2(1, 1)).norm() - (Vec2(10.125, 11.875) - Vec2(1, 1)).norm(), 1e-5);
  EXPECT_EQ(w.last_heading(), 0.0);
}

TEST(TaskGeometryTest, GeodesicGoesAroundThePillar) {
  auto plan = test::room_plan();
  plan->spec.targets[0].position = Vec2(2.625, 1.5);  // east of the pillar
  const auto geo = make_task_geometry(*plan, 0);
  const Vec2 west(1.375, 1.5);
  // Blocked straight line: the geodesic exceeds the Euclidean distance between cell centres.
  EXPECT_GT(geo->geodesic_at(west), 1.25 + 0.2);
  EXPECT_EQ(geo->geodesic_at(Vec2(2.625, 1.5)), 0.0);
  EXPECT_NEAR(geo->geodesic_at(Vec2(3.125, 1.625)), 0.5, 1e-6);  // two cells east, same row
  EXPECT_TRUE(std::isinf(geo->geodesic_at(Vec2(2.0, 1.5))));    // inside the pillar
}

}  // namespace
}  // namespace wdt

namespace wdt {
namespace {
// Mapping on: the decision step uses the local planner on the robot's own map; in the box room a
// heading straight at the pillar still makes progress and ends near the subgoal or blocked.
TEST(WorldDecision, PlannerOnOwnMapReachesSubgoal) {
  auto plan = test::box_room_plan();
  plan->spec.start = Pose2{0.6, 1.57, 0.0};
  plan->spec.targets[0].position = Vec2(3.6, 0.4);
  auto field = test::make_field(*plan, [](const Vec2& q) { return test::los_channel(q, Vec2(3.6, 0.4)); });
  SimConfig cfg = test::noiseless();
  cfg.mapping = true;
  World w(cfg);
  w.reset(test::make_task(plan, field));
  const StepResult r = w.step_heading(0.0);  // subgoal (1.6, 1.57), 0.22 m before the pillar
  EXPECT_GT(r.reward[kRewPrimitives], 0.0f);
  EXPECT_LE(r.reward[kRewPrimitives], 12.0f);
  EXPECT_NEAR(w.true_pose().x, 1.6, 0.3);
  EXPECT_NEAR(w.true_pose().y, 1.57, 0.3);
  EXPECT_EQ(r.reward[kRewCollision], 0.0f);
}
}  // namespace
}  // namespace wdt
