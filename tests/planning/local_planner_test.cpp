#include "wdt/planning/local_planner.hpp"

#include <gtest/gtest.h>

#include "planning/robot_map.hpp"

namespace wdt {
namespace {

using test::RobotMap;

// Runs the planner against a "true" world (collision when the forward's end cell is an obstacle
// there) until it reports reached/blocked; returns the final status and counts steps.
struct RunResult {
  PlannerStatus status;
  int steps = 0;
  int collisions = 0;
  Pose2 pose;
};
RunResult run(LocalPlanner& lp, const RobotMap& known, const RobotMap& truth, Pose2 pose,
              const Vec2& goal, int max_steps = 400) {
  RunResult r{PlannerStatus::kBlocked, 0, 0, pose};
  for (; r.steps < max_steps; ++r.steps) {
    const PlannerDecision d = lp.next_action(pose, known.view(), goal, ActionSteps{});
    if (d.status != PlannerStatus::kAct) {
      r.status = d.status;
      break;
    }
    const Pose2 next = apply_action(pose, d.action, ActionSteps{});
    if (d.action == Action::kForward && truth.obstacle(next.position())) {
      lp.report_collision(pose);
      ++r.collisions;
    } else {
      pose = next;
    }
  }
  r.pose = pose;
  return r;
}

const std::vector<std::string> kRoom = {
    "................",
    "................",
    "................",
    "......#.........",
    "......#.........",
    "......#.........",
    "......#.........",
    "......#.........",
    "......#.........",
    "......#.........",
    "......#.........",
    "......#.........",
    "......#.........",
    "................",
    "................",
    "................"};

TEST(LocalPlanner, ReachesASubgoalAroundAWall) {
  const RobotMap map(kRoom);
  LocalPlanner lp;
  const Pose2 start{0.625, 1.625, 0.0};  // left of the wall (wall at x in [1.5, 1.75))
  const Vec2 goal(3.0, 1.625);           // right of it
  const RunResult r = run(lp, map, map, start, goal);
  EXPECT_EQ(r.status, PlannerStatus::kReached);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_LE((r.pose.position() - goal).norm(), 0.25);
  // The detour around the wall's end: at least |start - (1.625, 3.25)| + |(1.625, 3.25) - goal|
  // of forward motion, i.e. > 13 forwards; and not absurdly long.
  EXPECT_GT(r.steps, 13);
  EXPECT_LT(r.steps, 60);
}

TEST(LocalPlanner, TurnsTowardTheWaypointFirst) {
  const RobotMap map(std::vector<std::string>(16, std::string(16, '.')));
  LocalPlanner lp;
  // Subgoal straight to the left (+y) of a robot facing +x: turn left (CCW).
  PlannerDecision d = lp.next_action(Pose2{2.0, 2.0, 0.0}, map.view(), Vec2(2.0, 3.0), ActionSteps{});
  EXPECT_EQ(d.status, PlannerStatus::kAct);
  EXPECT_EQ(d.action, Action::kLeft);
  d = lp.next_action(Pose2{2.0, 2.0, 0.0}, map.view(), Vec2(2.0, 1.0), ActionSteps{});
  EXPECT_EQ(d.action, Action::kRight);
  // Within half a turn step (5 deg) of the waypoint's bearing: forward.
  d = lp.next_action(Pose2{2.0, 2.0, deg2rad(86.0)}, map.view(), Vec2(2.0, 3.0), ActionSteps{});
  EXPECT_EQ(d.action, Action::kForward);
  d = lp.next_action(Pose2{2.0, 2.0, deg2rad(84.0)}, map.view(), Vec2(2.0, 3.0), ActionSteps{});
  EXPECT_EQ(d.action, Action::kLeft);
  d = lp.next_action(Pose2{2.0, 2.0, 0.0}, map.view(), Vec2(2.1, 2.1), ActionSteps{});
  EXPECT_EQ(d.status, PlannerStatus::kReached);
}

TEST(LocalPlanner, MissToleranceLeavesSmallHeadingErrorsAlone) {
  const RobotMap map(std::vector<std::string>(16, std::string(16, '.')));
  // Waypoint 1 m ahead (+y), heading 8 deg off: the default corrects (left), a 0.15 m miss
  // tolerance goes straight (1 m x sin 8 deg = 0.14 m), a 0.1 m one corrects again.
  const Pose2 pose{2.0, 2.0, deg2rad(82.0)};
  LocalPlanner plain;
  EXPECT_EQ(plain.next_action(pose, map.view(), Vec2(2.0, 3.0), ActionSteps{}).action, Action::kLeft);
  LocalPlannerOptions loose;
  loose.miss_tolerance = 0.15;
  LocalPlanner tolerant(loose);
  EXPECT_EQ(tolerant.next_action(pose, map.view(), Vec2(2.0, 3.0), ActionSteps{}).action, Action::kForward);
  loose.miss_tolerance = 0.1;
  LocalPlanner tight(loose);
  EXPECT_EQ(tight.next_action(pose, map.view(), Vec2(2.0, 3.0), ActionSteps{}).action, Action::kLeft);
  // Behind the robot no tolerance helps: it turns.
  loose.miss_tolerance = 0.5;
  LocalPlanner wide(loose);
  EXPECT_EQ(
      wide.next_action(Pose2{2.0, 2.0, -deg2rad(90.0)}, map.view(), Vec2(2.0, 3.0), ActionSteps{}).status,
      PlannerStatus::kAct);
  EXPECT_NE(
      wide.next_action(Pose2{2.0, 2.0, -deg2rad(90.0)}, map.view(), Vec2(2.0, 3.0), ActionSteps{}).action,
      Action::kForward);
}

TEST(LocalPlanner, BlockedWhenWalledOff) {
  std::vector<std::string> rows(16, std::string(16, '.'));
  for (int k = 9; k <= 13; ++k) rows[2][static_cast<std::size_t>(k)] = rows[6][static_cast<std::size_t>(k)] = '#';
  for (int r = 2; r <= 6; ++r) rows[static_cast<std::size_t>(r)][9] = rows[static_cast<std::size_t>(r)][13] = '#';
  const RobotMap map(rows);  // a closed box around cell (11, 11)
  LocalPlanner lp;
  const PlannerDecision d = lp.next_action(Pose2{0.625, 0.625, 0.0}, map.view(), Vec2(2.875, 2.875), ActionSteps{});
  EXPECT_EQ(d.status, PlannerStatus::kBlocked);
  // A subgoal inside a known obstacle is blocked too; outside the map as well.
  EXPECT_EQ(lp.next_action(Pose2{0.625, 0.625, 0.0}, map.view(), Vec2(2.375, 2.375), ActionSteps{}).status,
            PlannerStatus::kBlocked);
  EXPECT_EQ(lp.next_action(Pose2{0.625, 0.625, 0.0}, map.view(), Vec2(9.0, 1.0), ActionSteps{}).status,
            PlannerStatus::kBlocked);
}

TEST(LocalPlanner, CollisionRecoveryAroundAnUnmappedObstacle) {
  // The robot's map knows nothing; the world has a 3-cell wall across the straight line.
  const RobotMap unknown(std::vector<std::string>(16, std::string(16, '?')));
  std::vector<std::string> world(16, std::string(16, '.'));
  for (int r = 7; r <= 9; ++r) world[static_cast<std::size_t>(r)][8] = '#';
  const RobotMap truth(world);
  LocalPlanner lp;
  const Pose2 start{1.125, 1.875, 0.0};  // row iy = 7, facing the wall at ix = 8
  const Vec2 goal(3.375, 1.875);
  const RunResult r = run(lp, unknown, truth, start, goal);
  EXPECT_EQ(r.status, PlannerStatus::kReached);
  EXPECT_GE(r.collisions, 1);
  EXPECT_LE(r.collisions, lp.options().max_collisions);
}

TEST(LocalPlanner, GivesUpAfterMaxCollisions) {
  // An unmapped wall right across the room: every bump marks one cell; after max_collisions the
  // planner reports blocked instead of bumping forever.
  const RobotMap unknown(std::vector<std::string>(16, std::string(16, '?')));
  std::vector<std::string> world(16, std::string(16, '.'));
  for (auto& row : world) row[8] = '#';
  const RobotMap truth(world);
  LocalPlanner lp;
  const RunResult r = run(lp, unknown, truth, Pose2{1.125, 1.875, 0.0}, Vec2(3.375, 1.875), 2000);
  EXPECT_EQ(r.status, PlannerStatus::kBlocked);
  EXPECT_EQ(r.collisions, lp.options().max_collisions);
  EXPECT_LT(r.steps, 2000);
  // reset() forgets the overlay: the next episode plans straight through again.
  lp.reset();
  EXPECT_EQ(lp.next_action(Pose2{1.125, 1.875, 0.0}, unknown.view(), Vec2(3.375, 1.875), ActionSteps{}).action,
            Action::kForward);
}

}  // namespace
}  // namespace wdt
