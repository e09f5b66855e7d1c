// The decision step's execution layer (wdt/sim/decision_executor.hpp): subgoals shortened before
// what the robot's map holds as occupied, blocked headings answered by one turn, and no collision
// with a mapped wall through the decision step, in World and VecEnv alike (the learned navigator's
// path is in tests/policy/navigator_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/sim_test_util.hpp"
#include "wdt/sim/decision_executor.hpp"
#include "wdt/sim/vec_env.hpp"
#include "wdt/sim/world.hpp"

namespace wdt {
namespace {

/// A hand-made 20 x 20 map of 0.25 m cells from the origin, all explored and free until occupy().
struct HandMap {
  GridSpec spec;
  std::vector<float> data;
  HandMap() {
    spec.cell = 0.25;
    spec.width = spec.height = 20;
    data.assign(2 * spec.size(), 0.0f);
    for (std::size_t i = 0; i < spec.size(); ++i) data[spec.size() + i] = 1.0f;  // explored
  }
  void occupy(int ix, int iy) { data[static_cast<std::size_t>(iy * spec.width + ix)] = 1.0f; }  // probability 1
  MapView view() const { return MapView::from_buffer(spec, data.data()); }
};

/// The wall column ix = 10 (x in [2.5, 2.75)) across the whole map.
struct WallMap : HandMap {
  WallMap() {
    for (int iy = 0; iy < spec.height; ++iy) occupy(10, iy);
  }
};

SimConfig long_subgoals() {
  SimConfig c = test::noiseless();
  c.subgoal_distance = 2.0;
  return c;
}

TEST(DecisionExecutor, SubgoalBeyondAWallStopsAtTheLastFreeCellBeforeIt) {
  const WallMap m;
  DecisionExecutor ex(long_subgoals());
  // From cell 4 (x = 1.125) heading east, 2 m would end at x = 3.125, past the wall. Column 9 is
  // the wall's inflation (robot radius 0.15 m > half a cell), so the last free cell is column 8,
  // and the subgoal is the last line sample (a quarter cell apart) inside it.
  const Pose2 pose{1.125, 2.625, 0.0};
  const SubgoalChoice east = ex.choose_subgoal(pose, m.view(), 0.0);
  EXPECT_FALSE(east.blocked);
  EXPECT_TRUE(east.shortened);
  EXPECT_EQ(m.spec.cell_of(east.subgoal).ix, 8);
  EXPECT_NEAR(east.distance, 2.25 - 1.125 - 0.0625, 1e-9);
  EXPECT_NEAR(east.subgoal.y(), pose.y, 1e-12);
  // Northward nothing is in the way: the full subgoal distance.
  const SubgoalChoice north = ex.choose_subgoal(pose, m.view(), kPi / 2);
  EXPECT_FALSE(north.blocked);
  EXPECT_FALSE(north.shortened);
  EXPECT_NEAR(north.distance, 2.0, 1e-12);
  EXPECT_NEAR(north.subgoal.y(), 2.625 + 2.0, 1e-9);
  // Westward the map ends 1.125 m away (x = 0): the line stops at its edge.
  const SubgoalChoice west = ex.choose_subgoal(pose, m.view(), kPi);
  EXPECT_TRUE(west.shortened);
  EXPECT_NEAR(west.distance, 1.125, 1e-9);
}

TEST(DecisionExecutor, HeadingIntoAnAdjacentWallIsBlockedButLeavingItIsNot) {
  const WallMap m;
  DecisionExecutor ex(long_subgoals());
  // Cell 8 faces the inflated column 9: under one forward step (0.25 m) of free line.
  const SubgoalChoice into = ex.choose_subgoal(Pose2{2.125, 2.625, 0.0}, m.view(), 0.0);
  EXPECT_TRUE(into.blocked);
  EXPECT_EQ(into.distance, 0.0);
  // Standing in the inflation (cell 9) and turning away: crossing the inflation is allowed.
  const SubgoalChoice away = ex.choose_subgoal(Pose2{2.375, 2.625, 0.0}, m.view(), kPi);
  EXPECT_FALSE(away.blocked);
  EXPECT_NEAR(away.distance, 2.0, 1e-12);
  EXPECT_EQ(m.spec.cell_of(away.subgoal).ix, 1);
  // Standing in the inflation and facing the wall itself: blocked.
  EXPECT_TRUE(ex.choose_subgoal(Pose2{2.375, 2.625, 0.0}, m.view(), 0.0).blocked);
  // A heading at +-45 deg into the wall is shortened as well (the line meets column 9 sooner).
  const SubgoalChoice diag = ex.choose_subgoal(Pose2{1.125, 2.625, 0.0}, m.view(), kPi / 4);
  EXPECT_TRUE(diag.shortened);
  EXPECT_LT(m.spec.cell_of(diag.subgoal).ix, 9);
}

TEST(DecisionExecutor, ABlockedHeadingTakesOneTurnTowardItAndNoForwardStep) {
  const WallMap m;
  DecisionExecutor ex(long_subgoals());
  std::vector<Action> taken;
  Pose2 est{2.125, 2.625, 0.0};
  const auto run = [&](Action a) {
    taken.push_back(a);
    if (a == Action::kLeft) est.phi += deg2rad(10.0);
    if (a == Action::kRight) est.phi -= deg2rad(10.0);
    return PrimitiveFeedback{est, false, false};
  };
  const MapView v = m.view();
  DecisionOutcome out = ex.execute(est, &v, 0.0, run);
  EXPECT_TRUE(out.blocked);
  EXPECT_EQ(out.primitives, 1);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0], Action::kLeft);  // heading 0: the documented left turn
  taken.clear();
  out = ex.execute(est, &v, -0.05, run);  // still into the wall, a little to the right
  EXPECT_TRUE(out.blocked);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0], Action::kRight);
}

/// A box instead of the wall: cells ix 8-9, iy 9-11 (x in [2, 2.5),
/// y in [2.25, 3)), obstacle probability 1.
struct BoxMap : HandMap {
  BoxMap() {
    for (int iy = 9; iy <= 11; ++iy)
      for (int ix = 8; ix <= 9; ++ix) occupy(ix, iy);
  }
};

TEST(DecisionExecutor, AHeadingPastABoxKeepsItsSubgoalBeyondItWhereTheWayRoundIsShort) {
  const BoxMap m;
  const Pose2 pose{1.125, 2.625, 0.0};  // cell (4, 10), the box 0.9 m ahead
  // Off: the subgoal stops before the box's inflation (column 7 is inflated, 6 is the last free).
  SimConfig off = long_subgoals();
  off.subgoal_detour_ratio = 0.0;
  const SubgoalChoice before = DecisionExecutor(off).choose_subgoal(pose, m.view(), 0.0);
  EXPECT_TRUE(before.shortened);
  EXPECT_FALSE(before.around);
  EXPECT_EQ(m.spec.cell_of(before.subgoal).ix, 6);
  // On (ratio 2): the way round the box to 2 m along the heading is ~2.3 m <= 4 m, so the
  // subgoal stays at the full distance beyond it.
  SimConfig on = long_subgoals();
  on.subgoal_detour_ratio = 2.0;
  DecisionExecutor ex(on);
  const SubgoalChoice past = ex.choose_subgoal(pose, m.view(), 0.0);
  EXPECT_TRUE(past.around);
  EXPECT_FALSE(past.shortened);
  EXPECT_FALSE(past.blocked);
  EXPECT_NEAR(past.distance, 2.0, 1e-12);
  EXPECT_EQ(m.spec.cell_of(past.subgoal).ix, 12);
  // Walked on noise-free kinematics: the robot goes round the box to the far side and never
  // stands on one of its cells.
  Pose2 est = pose;
  const auto run = [&](Action a) {
    if (a == Action::kLeft) est.phi = wrap_angle(est.phi + deg2rad(10.0));
    if (a == Action::kRight) est.phi = wrap_angle(est.phi - deg2rad(10.0));
    if (a == Action::kForward) est = Pose2{est.x + 0.25 * std::cos(est.phi), est.y + 0.25 * std::sin(est.phi), est.phi};
    const GridIndex c = m.spec.cell_of(est.position());
    EXPECT_FALSE(c.ix >= 8 && c.ix <= 9 && c.iy >= 9 && c.iy <= 11) << "on the box at " << c.ix << ", " << c.iy;
    return PrimitiveFeedback{est, false, false};
  };
  const MapView v = m.view();
  for (int k = 0; k < 3 && est.x < 2.75; ++k) ex.execute(est, &v, angle_diff(0.0, est.phi), run);
  EXPECT_GT(est.x, 2.75);  // past the box
  // Where the way round is long (a wall across the whole map), the subgoal stays before it.
  const WallMap wall;
  const SubgoalChoice walled = DecisionExecutor(on).choose_subgoal(pose, wall.view(), 0.0);
  EXPECT_FALSE(walled.around);
  EXPECT_TRUE(walled.shortened);
  EXPECT_EQ(wall.spec.cell_of(walled.subgoal).ix, 8);
}

/// Walks decision steps toward absolute heading `goal` on noise-free kinematics from est; fails
/// the test if the robot stands on an occupied cell of m. Returns the final estimate.
Pose2 walk_heading(DecisionExecutor& ex, const HandMap& m, Pose2 est, double goal, int decisions) {
  const auto run = [&](Action a) {
    if (a == Action::kLeft) est.phi = wrap_angle(est.phi + deg2rad(10.0));
    if (a == Action::kRight) est.phi = wrap_angle(est.phi - deg2rad(10.0));
    if (a == Action::kForward) est = Pose2{est.x + 0.25 * std::cos(est.phi), est.y + 0.25 * std::sin(est.phi), est.phi};
    const GridIndex c = m.spec.cell_of(est.position());
    EXPECT_EQ(m.data[static_cast<std::size_t>(c.iy * m.spec.width + c.ix)], 0.0f) << "on a wall at " << c.ix << ", " << c.iy;
    return PrimitiveFeedback{est, false, false};
  };
  const MapView v = m.view();
  for (int k = 0; k < decisions; ++k) ex.execute(est, &v, angle_diff(goal, est.phi), run);
  return est;
}

TEST(DecisionExecutor, ALineAlongAWallOrThroughATwoCellDoorIsWalkedWithoutTheInflation) {
  SimConfig off = test::noiseless();
  off.subgoal_lax_retry = false;
  const SimConfig on = test::noiseless();
  ASSERT_TRUE(on.subgoal_lax_retry);  // the default
  // A wall along row iy = 9 (y in [2.25, 2.5)); the robot in the next row (its inflation),
  // heading east along it: every cell of the line is inflated.
  HandMap along;
  for (int ix = 0; ix < along.spec.width; ++ix) along.occupy(ix, 9);
  const Pose2 beside{1.125, 2.625, 0.0};
  EXPECT_TRUE(DecisionExecutor(off).choose_subgoal(beside, along.view(), 0.0).blocked);
  DecisionExecutor lax(on);
  const SubgoalChoice c = lax.choose_subgoal(beside, along.view(), 0.0);
  EXPECT_FALSE(c.blocked);
  EXPECT_TRUE(c.lax);
  EXPECT_NEAR(c.distance, 1.0, 1e-12);
  const Pose2 end = walk_heading(lax, along, beside, 0.0, 3);
  EXPECT_GT(end.x, beside.x + 2.0);
  // The wall column ix = 10 with a door two cells wide (iy 10-11, y in [2.5, 3)): both door cells
  // are inflated. From the cell before it, heading east through the door.
  WallMap door;
  door.data[static_cast<std::size_t>(10 * door.spec.width + 10)] = 0.0f;
  door.data[static_cast<std::size_t>(11 * door.spec.width + 10)] = 0.0f;
  const Pose2 before{2.375, 2.70, 0.0};
  EXPECT_TRUE(DecisionExecutor(off).choose_subgoal(before, door.view(), 0.0).blocked);
  DecisionExecutor through(on);
  EXPECT_TRUE(through.choose_subgoal(before, door.view(), 0.0).lax);
  EXPECT_GT(walk_heading(through, door, before, 0.0, 2).x, 3.0);  // past the wall (x 2.75)
  // Straight into the wall the retry does not help: its line ends at the wall, so the heading
  // stays blocked (the robot is not brought up against it).
  const Pose2 facing{2.375, 1.125, 0.0};  // cell (9, 4), the wall's inflation
  const SubgoalChoice into = DecisionExecutor(on).choose_subgoal(facing, door.view(), 0.0);
  EXPECT_TRUE(into.blocked);
  EXPECT_FALSE(into.lax);
  // Nor where the line runs onto cells the map has not seen.
  HandMap unseen;
  for (int ix = 0; ix < unseen.spec.width; ++ix) unseen.occupy(ix, 9);
  for (int ix = 8; ix < unseen.spec.width; ++ix) unseen.data[unseen.spec.size() + static_cast<std::size_t>(10 * unseen.spec.width + ix)] = 0.0f;
  EXPECT_TRUE(DecisionExecutor(on).choose_subgoal(beside, unseen.view(), 0.0).blocked);
}

TEST(DecisionExecutor, AForwardThatBumpedIsNotRepeatedFromTheSameSpot) {
  // The robot's map is free everywhere, but every forward bumps (what the robot hits is not where
  // its drifting estimate puts it: a learned policy pushed into a door jamb 892 times so, map R).
  // After max_collisions bumps toward one subgoal the planner gives the subgoal up, and the
  // straight-line fallback used to take the same forward again, decision after decision. A
  // forward that bumped is not repeated from the same spot within 30 deg of its heading.
  GridSpec spec;
  spec.cell = 0.25;
  spec.width = spec.height = 100;
  spec.origin = Vec2(-2.0, -0.75);
  std::vector<float> data(2 * spec.size(), 0.0f);
  for (std::size_t i = 0; i < spec.size(); ++i) data[spec.size() + i] = 1.0f;  // explored, free
  const MapView v = MapView::from_buffer(spec, data.data());
  DecisionExecutor ex(test::noiseless());
  Pose2 est{2.508, 17.265, 1.775};  // the estimate of that episode
  std::vector<double> bumped_headings;
  int forwards = 0;
  const auto run = [&](Action a) {
    if (a == Action::kLeft) est.phi = wrap_angle(est.phi + deg2rad(10.0));
    if (a == Action::kRight) est.phi = wrap_angle(est.phi - deg2rad(10.0));
    if (a != Action::kForward) return PrimitiveFeedback{est, false, false};
    ++forwards;
    for (const double h : bumped_headings)
      EXPECT_GE(std::abs(angle_diff(est.phi, h)), deg2rad(30.0) - 1e-9) << "forward " << forwards;
    bumped_headings.push_back(est.phi);
    return PrimitiveFeedback{est, true, false};  // bumped: the robot and its estimate stay
  };
  // A policy that keeps asking for the same absolute heading, for 100 decisions.
  const double goal_heading = 1.775;
  for (int k = 0; k < 100; ++k) ex.execute(est, &v, angle_diff(goal_heading, est.phi), run);
  // Each bump closes a 60 deg cone of the spot: at most 6 forwards over the whole circle.
  EXPECT_LE(forwards, 6);
  EXPECT_GE(forwards, 1);
}

// ---- World and VecEnv on the box room (real mesh, depth fan, OctoMap) --------------------------

std::shared_ptr<const FloorPlan> box_room() {
  static const std::shared_ptr<const FloorPlan> plan = test::box_room_plan();
  return plan;
}

Task box_task() {
  auto plan = box_room();
  const Vec2 tx = plan->spec.targets[0].position;
  auto field = test::make_field(*plan, [&](const Vec2& p) { return test::los_channel(p, tx); });
  return test::make_task(plan, field, 0);
}

/// Decision steps straight ahead (heading 0) from the start, which faces the north wall 2.47 m
/// away; returns the collisions and how many steps were reported blocked.
struct Straight {
  int collisions = 0, blocked = 0;
  double final_y = 0.0;
};
Straight drive_north(SimConfig cfg, int decisions) {
  World w(cfg);
  w.reset(box_task());
  Straight s;
  for (int k = 0; k < decisions && !w.done(); ++k) {
    const StepResult r = w.step_heading(0.0);
    s.collisions += r.reward[kRewCollision] > 0.0f ? 1 : 0;
    s.blocked += r.blocked ? 1 : 0;
    EXPECT_EQ(r.reward[kRewBlocked], r.blocked ? 1.0f : 0.0f);
  }
  s.final_y = w.true_pose().y;
  return s;
}

TEST(WorldDecision, HeadingStraightIntoAMappedWallNeverCollides) {
  SimConfig cfg = test::noiseless();
  ASSERT_TRUE(SimConfig{}.mapping);  // the default
  const Straight mapped = drive_north(cfg, 12);
  EXPECT_EQ(mapped.collisions, 0);
  EXPECT_GE(mapped.blocked, 1);          // it ends up facing the wall, refusing to go on
  EXPECT_GT(mapped.final_y, 2.0);        // yet it drove up to it (the wall's inner face: 3.07)
  EXPECT_LT(mapped.final_y, 3.07 - 0.15);
  // The same steps without a map walk the straight line into the wall.
  cfg.mapping = false;
  const Straight blind = drive_north(cfg, 12);
  EXPECT_GE(blind.collisions, 1);
  EXPECT_EQ(blind.blocked, 0);
}

TEST(WorldDecision, FacingAnAdjacentWallIsBlockedAndOnlyTurns) {
  World w(test::noiseless());
  w.reset(box_task());
  // The start faces north with the west wall 0.53 m to its left; nine left turns face it (and
  // the depth fan maps it).
  for (int i = 0; i < 9; ++i) w.step(Action::kLeft);
  const Pose2 before = w.true_pose();
  const StepResult r = w.step_heading(0.0);
  EXPECT_TRUE(r.blocked);
  EXPECT_EQ(r.reward[kRewBlocked], 1.0f);
  EXPECT_EQ(r.reward[kRewPrimitives], 1.0f);
  EXPECT_EQ(r.reward[kRewCollision], 0.0f);
  EXPECT_EQ(w.last_action(), static_cast<int>(Action::kLeft));
  EXPECT_NEAR(w.true_pose().x, before.x, 1e-12);  // no forward step
  EXPECT_NEAR(w.true_pose().y, before.y, 1e-12);
  // Turning away from it is not blocked.
  EXPECT_FALSE(w.step_heading(kPi).blocked);
}

TEST(VecEnvDecision, HeadingsIntoWallsNeverCollideOnceMapped) {
  SimConfig cfg;  // the default: mapping on, noise on
  ASSERT_TRUE(cfg.mapping);
  const int n = 4;
  VecEnv env({box_task()}, n, cfg, 5, 2);
  std::vector<float> ahead(n, 0.0f);
  int collisions = 0, blocked = 0;
  for (int k = 0; k < 15; ++k) {
    env.step_heading(ahead.data());
    for (int i = 0; i < n; ++i) {
      collisions += env.reward()[i * kRewardColumns + kRewCollision] > 0.0f ? 1 : 0;
      blocked += env.reward()[i * kRewardColumns + kRewBlocked] > 0.0f ? 1 : 0;
    }
  }
  EXPECT_EQ(collisions, 0);
  EXPECT_GE(blocked, n);  // every env reaches the north wall and is refused at least once
  // Mapping off: the straight walk collides.
  cfg.mapping = false;
  VecEnv blind({box_task()}, n, cfg, 5, 2);
  int blind_collisions = 0;
  for (int k = 0; k < 15; ++k) {
    blind.step_heading(ahead.data());
    for (int i = 0; i < n; ++i) blind_collisions += blind.reward()[i * kRewardColumns + kRewCollision] > 0.0f ? 1 : 0;
  }
  EXPECT_GE(blind_collisions, n);
}

}  // namespace
}  // namespace wdt
