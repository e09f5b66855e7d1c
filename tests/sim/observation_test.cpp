// The observation contract (wdt/sim/observation.hpp): fields tile their groups, the vector
// environment's rows carry each named field's value, the final observation survives the
// auto-reset, the decision-heading mapping, and the step sizes flowing into the fewest-actions
// count.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <set>

#include "sim/sim_test_util.hpp"
#include "wdt/core/error.hpp"
#include "wdt/planning/fewest_actions.hpp"
#include "wdt/sim/local_map.hpp"
#include "wdt/sim/observation.hpp"
#include "wdt/sim/vec_env.hpp"

namespace wdt {
namespace {

float at(VecEnv& env, ObsGroup g, int env_index, int offset) {
  return env.observation(g)[env_index * obs_group(g).size + offset];
}

TEST(ObservationContract, FieldsTileEveryGroupOnce) {
  for (std::size_t g = 0; g < kObsGroups.size(); ++g) {
    std::vector<int> cover(static_cast<std::size_t>(kObsGroups[g].size), 0);
    for (const ObsField& f : kObsFields) {
      if (static_cast<std::size_t>(f.group) != g) continue;
      ASSERT_GE(f.offset, 0);
      ASSERT_LE(f.offset + f.size, kObsGroups[g].size) << f.name;
      for (int i = f.offset; i < f.offset + f.size; ++i) ++cover[static_cast<std::size_t>(i)];
    }
    for (int c : cover) EXPECT_EQ(c, 1) << "group " << kObsGroups[g].name;
  }
  std::set<std::string_view> names;
  for (const ObsField& f : kObsFields) EXPECT_TRUE(names.insert(f.name).second) << f.name;
  std::set<std::string_view> columns(kRewardColumnNames.begin(), kRewardColumnNames.end());
  EXPECT_EQ(columns.size(), static_cast<std::size_t>(kRewardColumns));
  EXPECT_EQ(kRewardColumnNames[kRewPrimitives], "primitives");
  EXPECT_EQ(kRewardColumnNames[kRewLinkState], "link_state");
}

TEST(ObservationContract, VecEnvRowsCarryTheNamedFields) {
  auto plan = test::box_room_plan();
  const Vec2 tx = plan->spec.targets[0].position;
  auto field = test::make_field(*plan, [&](const Vec2& p) { return test::los_channel(p, tx); });
  SimConfig cfg = test::noiseless();
  VecEnv env({test::make_task(plan, field)}, 2, cfg, 5);
  // Env 0 turns left, env 1 takes a decision step: prev says what each did.
  const auto kLeft = static_cast<std::int32_t>(Action::kLeft);
  const std::int32_t left[2] = {kLeft, kLeft};
  env.step(left);
  const float heading[2] = {0.3f, heading_of_bin(12, 24)};
  env.step_heading(heading);
  for (int i = 0; i < 2; ++i) {
    const World& w = env.world(i);
    const WirelessObservation& o = w.wireless();
    for (int p = 0; p < kMaxPaths; ++p) {
      const auto k = static_cast<std::size_t>(p);
      EXPECT_EQ(at(env, ObsGroup::kWireless, i, obs::kAoa + p), o.features[obs::kAoa + k]);
      EXPECT_EQ(at(env, ObsGroup::kMask, i, p), o.mask[static_cast<std::size_t>(p)]);
    }
    // Noise off, one LOS path: the AoA field is the bearing of the Tx from the true pose, the SNR
    // field the channel's SNR at the true cell.
    const Pose2& tp = w.true_pose();
    const Channel& ch = field->at(field->spec().cell_of(tp.position()));
    EXPECT_NEAR(at(env, ObsGroup::kWireless, i, obs::kAoa), angle_diff(ch.paths[0].aoa, tp.phi), 1e-5);
    EXPECT_EQ(at(env, ObsGroup::kWireless, i, obs::kAod), ch.paths[0].aod);
    EXPECT_EQ(at(env, ObsGroup::kWireless, i, obs::kSnr), ch.paths[0].snr_db);
    EXPECT_EQ(at(env, ObsGroup::kTotalSnr, i, 0), ch.total_snr_db);
    const Pose2 p = w.estimated_pose_from_start();
    EXPECT_EQ(at(env, ObsGroup::kPose, i, obs::kPoseX), static_cast<float>(p.x));
    EXPECT_EQ(at(env, ObsGroup::kPose, i, obs::kPoseY), static_cast<float>(p.y));
    EXPECT_EQ(at(env, ObsGroup::kPose, i, obs::kPosePhi), static_cast<float>(p.phi));
    EXPECT_EQ(at(env, ObsGroup::kPrev, i, obs::kPrevAction), static_cast<float>(w.last_action()));
    EXPECT_EQ(at(env, ObsGroup::kPrev, i, obs::kPrevHeading), heading[i]);
    EXPECT_NEAR(at(env, ObsGroup::kBearings, i, obs::kAoaSin), std::sin(at(env, ObsGroup::kWireless, i, obs::kAoa)),
                1e-6);
    EXPECT_NEAR(at(env, ObsGroup::kBearings, i, obs::kPrevHeadingCos), std::cos(heading[i]), 1e-6);
  }
  EXPECT_EQ(at(env, ObsGroup::kPrev, 1, obs::kPrevHeading), static_cast<float>(kPi));  // bin 12 of 24 is +pi
}

// The bearings group is the unit vector of each angle the other groups hold (a masked path: 0, 0),
// written by write_observation for the vector environment and the learned navigator alike.
TEST(ObservationContract, BearingsAreTheUnitVectorsOfTheAngles) {
  WirelessObservation w;
  const float aoa[kMaxPaths] = {0.5f, -2.9f, 3.1f, 0.0f, 1.0f};
  const float aod[kMaxPaths] = {-1.2f, 2.0f, -3.0f, 0.7f, 0.1f};
  for (int i = 0; i < kMaxPaths; ++i) {
    const auto k = static_cast<std::size_t>(i);
    w.features[obs::kAoa + k] = aoa[i];
    w.features[obs::kAod + k] = aod[i];
    w.features[obs::kSnr + k] = 10.0f;
    w.mask[k] = i < 3 ? 1.0f : 0.0f;  // paths 4 and 5 not detected
  }
  std::array<std::vector<float>, kObsGroupCount> rows;
  ObservationRow out;
  for (std::size_t g = 0; g < rows.size(); ++g) {
    rows[g].assign(static_cast<std::size_t>(kObsGroups[g].size), -7.0f);
    out[g] = rows[g].data();
  }
  write_observation(w, Pose2{1.0, 2.0, -2.5}, 1, 0.75, out);
  const std::vector<float>& b = rows[static_cast<std::size_t>(ObsGroup::kBearings)];
  for (int i = 0; i < kMaxPaths; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double on = i < 3 ? 1.0 : 0.0;
    EXPECT_NEAR(b[obs::kAoaCos + k], on * std::cos(aoa[i]), 1e-6) << i;
    EXPECT_NEAR(b[obs::kAoaSin + k], on * std::sin(aoa[i]), 1e-6) << i;
    EXPECT_NEAR(b[obs::kAodCos + k], on * std::cos(aod[i]), 1e-6) << i;
    EXPECT_NEAR(b[obs::kAodSin + k], on * std::sin(aod[i]), 1e-6) << i;
  }
  EXPECT_NEAR(b[obs::kPhiCos], std::cos(-2.5), 1e-6);
  EXPECT_NEAR(b[obs::kPhiCos + 1], std::sin(-2.5), 1e-6);
  EXPECT_NEAR(b[obs::kPrevHeadingCos], std::cos(0.75), 1e-6);
  EXPECT_NEAR(b[obs::kPrevHeadingCos + 1], std::sin(0.75), 1e-6);
  // A heading bin's score against the AoA is linear in the bearings: cos(theta - aoa).
  const float theta = heading_of_bin(2, 24);
  EXPECT_NEAR(std::cos(theta) * b[obs::kAoaCos] + std::sin(theta) * b[obs::kAoaSin], std::cos(theta - aoa[0]), 1e-6);
}

TEST(ObservationContract, FinalObservationSurvivesTheAutoReset) {
  auto plan = test::box_room_plan();
  const Vec2 tx = plan->spec.targets[0].position;
  auto field = test::make_field(*plan, [&](const Vec2& p) { return test::los_channel(p, tx); });
  SimConfig cfg = test::noiseless();
  cfg.horizon = 2;
  VecEnv env({test::make_task(plan, field)}, 1, cfg, 5);
  const std::int32_t right = static_cast<std::int32_t>(Action::kRight);
  env.step(&right);
  ASSERT_EQ(env.done()[0], 0);
  const float x_before = env.pose()[obs::kPosePhi];
  env.step(&right);
  ASSERT_EQ(env.done()[0], 1);
  // The new episode's first observation: nothing done yet, at the start.
  EXPECT_EQ(env.prev()[obs::kPrevAction], static_cast<float>(obs::kNoAction));
  EXPECT_EQ(env.pose()[obs::kPosePhi], 0.0f);
  // The finished episode's last one: two right turns from the start.
  const float* fin = env.final_observation(ObsGroup::kPrev);
  EXPECT_EQ(fin[obs::kPrevAction], static_cast<float>(right));
  const float* fin_pose = env.final_observation(ObsGroup::kPose);
  EXPECT_NEAR(fin_pose[obs::kPosePhi], 2.0 * -cfg.steps.turn, 1e-6);
  EXPECT_NEAR(x_before, -cfg.steps.turn, 1e-6);
}

TEST(HeadingOfBin, WrapsToMinusPiExclusivePlusPiInclusive) {
  EXPECT_EQ(heading_of_bin(0, 24), 0.0f);
  EXPECT_EQ(heading_of_bin(6, 24), static_cast<float>(kPi / 2));
  EXPECT_EQ(heading_of_bin(12, 24), static_cast<float>(kPi));  // exactly pi: +pi, never -pi
  EXPECT_GT(heading_of_bin(12, 24), 0.0f);
  EXPECT_EQ(heading_of_bin(18, 24), static_cast<float>(-kPi / 2));
  EXPECT_EQ(heading_of_bin(1, 2), static_cast<float>(kPi));
  try {
    heading_of_bin(24, 24);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("24 is outside 0..23"), std::string::npos) << e.what();
  }
  EXPECT_THROW(heading_of_bin(0, 0), Error);
}

TEST(ActionStepsFlow, NonDefaultStepsChangeTheFewestActionsCount) {
  // Open corridor: from (0.125, 0.125) facing +x to x = 4.125 (goal radius 0.5): 3.5 m of forwards.
  auto plan = test::open_plan(20, 3, Pose2{0.125, 0.125, 0.0}, Vec2(4.125, 0.125));
  const Pose2 start{0.125, 0.125, 0.0};
  ActionSteps steps;
  EXPECT_EQ(fewest_actions(plan->grid, start, Vec2(4.125, 0.125), steps)->count, 14);  // 3.5 / 0.25
  steps.forward = 0.5;
  EXPECT_EQ(fewest_actions(plan->grid, start, Vec2(4.125, 0.125), steps)->count, 7);   // 3.5 / 0.5
  // Target behind: a half turn is 18 turns of 10 deg, 12 of 15 deg.
  ActionSteps turn15;
  turn15.turn = deg2rad(15.0);
  const auto r10 = fewest_actions(plan->grid, Pose2{0.125, 0.375, kPi}, Vec2(4.125, 0.375), ActionSteps{});
  const auto r15 = fewest_actions(plan->grid, Pose2{0.125, 0.375, kPi}, Vec2(4.125, 0.375), turn15);
  ASSERT_TRUE(r10 && r15);
  EXPECT_EQ(r10->count - r15->count, 18 - 12);
  const Pose2 back{0.125, 0.375, kPi};
  EXPECT_TRUE(replay_reaches(plan->grid, back, Vec2(4.125, 0.375), r15->actions, turn15, 0.5));
  EXPECT_FALSE(replay_reaches(plan->grid, back, Vec2(4.125, 0.375), r15->actions, ActionSteps{}, 0.5));
  // The cache keys on the steps: another step size is another entry.
  EXPECT_NE(fewest_actions_key(plan->grid, start, Vec2(4.125, 0.125), ActionSteps{}, {}),
            fewest_actions_key(plan->grid, start, Vec2(4.125, 0.125), turn15, {}));
}

TEST(ActionStepsFlow, TurnsOffTheHeadingLatticeAreRefused) {
  SimConfig cfg;
  cfg.steps.turn = deg2rad(7.0);  // 360 / 7 is no whole number of headings
  try {
    cfg.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sim.turn_step"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("whole number of headings"), std::string::npos) << e.what();
  }
  auto plan = test::open_plan(8, 3, Pose2{0.125, 0.125, 0.0}, Vec2(1.5, 0.125));
  EXPECT_THROW(fewest_actions(plan->grid, Pose2{0.125, 0.125, 0.0}, Vec2(1.5, 0.125), cfg.steps), Error);
  cfg.steps.turn = deg2rad(10.0);
  cfg.steps.forward = 0.0;
  try {
    cfg.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sim.forward_step"), std::string::npos) << e.what();
  }
}


// The policy's map crop (wdt/sim/local_map.hpp) on a hand-made map at a known pose: 40 x 40 cells
// of 0.25 m from (0, 0), an obstacle at cell (20, 30), explored free at (24, 20). From (5, 5)
// facing +y (ahead = +y, left = -x), crop cell (i, j) centres at ahead (15.5 - i) d, left
// (15.5 - j) d: the obstacle (centre 5.125, 7.625) is crop cell (5, 16), the free cell
// (6.125, 5.125) is (15, 20). Everything else is unknown (0, 0).
TEST(LocalMap, CropReadsHandCheckedCellsAndTurnsWithTheHeading) {
  GridSpec spec;
  spec.origin = Vec2(0.0, 0.0);
  spec.cell = 0.25;
  spec.width = spec.height = 40;
  std::vector<float> data(2 * spec.size(), 0.0f);
  const auto at = [&](int ix, int iy) { return static_cast<std::size_t>(iy * 40 + ix); };
  data[at(20, 30)] = 0.9f;
  data[spec.size() + at(20, 30)] = 1.0f;
  data[at(24, 20)] = 0.2f;
  data[spec.size() + at(24, 20)] = 1.0f;
  const MapView view = MapView::from_buffer(spec, data.data());
  std::vector<float> crop(kLocalMapFeatures, -1.0f);
  constexpr int s = kLocalMapCells;
  const auto sum = [&](int offset) { return std::accumulate(crop.begin() + offset, crop.begin() + offset + s * s, 0.0f); };
  write_local_map(&view, Pose2{5.0, 5.0, kPi / 2}, crop.data());
  EXPECT_EQ(crop[obs::kLocalOccupied + 5 * s + 16], 1.0f);
  EXPECT_EQ(crop[obs::kLocalFree + 5 * s + 16], 0.0f);
  EXPECT_EQ(crop[obs::kLocalFree + 15 * s + 20], 1.0f);
  EXPECT_EQ(sum(obs::kLocalOccupied), 1.0f);
  EXPECT_EQ(sum(obs::kLocalFree), 1.0f);
  // Facing -x (ahead = -x, left = -y): the obstacle is at ahead -0.125 (i 16), left -2.625 (j 26).
  write_local_map(&view, Pose2{5.0, 5.0, kPi}, crop.data());
  EXPECT_EQ(crop[obs::kLocalOccupied + 16 * s + 26], 1.0f);
  EXPECT_EQ(sum(obs::kLocalOccupied), 1.0f);
  // No map (mapping off): all unknown.
  write_local_map(nullptr, Pose2{5.0, 5.0, 0.0}, crop.data());
  EXPECT_EQ(sum(obs::kLocalOccupied) + sum(obs::kLocalFree), 0.0f);
}

}  // namespace
}  // namespace wdt
