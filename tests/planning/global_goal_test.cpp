#include "wdt/planning/global_goal.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/robot_map.hpp"

namespace wdt {
namespace {

// 24 x 10 cells of 0.25 m. A 3-cell-wide explored corridor (iy 1..3, ix 1..15) between walls,
// open to unknown space at its right end (x = 4 m); above it, a 3-cell door (ix 2..4, iy 4) into
// a walled closet of 3 x 2 unknown cells (ix 2..4, iy 5..6). `closed_end`: a wall at ix 17 turns
// the open end into a 1 x 3 unknown pocket.
test::RobotMap corridor_and_closet(bool closed_end) {
  std::vector<std::string> rows(10, std::string(24, '?'));
  auto set = [&](int ix, int iy, char c) { rows[static_cast<std::size_t>(9 - iy)][static_cast<std::size_t>(ix)] = c; };
  for (int ix = 0; ix <= 15; ++ix) {
    set(ix, 0, '#');
    set(ix, 4, '#');
    for (int iy = 1; iy <= 3; ++iy) set(ix, iy, ix == 0 ? '#' : '.');
  }
  for (int ix = 2; ix <= 4; ++ix) set(ix, 4, '.');  // the closet's door
  for (int ix = 1; ix <= 5; ++ix) set(ix, 7, '#');
  for (int iy = 5; iy <= 6; ++iy) {
    set(1, iy, '#');
    set(5, iy, '#');
  }
  if (closed_end) {
    for (int iy = 0; iy <= 4; ++iy) set(17, iy, '#');
    set(16, 0, '#');
    set(16, 4, '#');
  }
  return test::RobotMap(rows);
}

const Pose2 kRobot{0.875, 0.625, 0.0};  // centre of cell (3, 2), below the closet's door

TEST(GlobalGoal, VisibleUnknownAreaOfAWalledCloset) {
  const auto map = corridor_and_closet(false);
  // From the door's middle cell every one of the closet's 6 unknown cells is in view, nothing
  // else unknown is (walls all around): exactly 6 cells of 0.0625 m^2.
  EXPECT_DOUBLE_EQ(visible_unknown_area(map.view(), Vec2(0.875, 1.125), 3.2, 72), 6 * 0.0625);
  // Range 0.3 m (one cell and a bit): only the row next to the door, 3 cells at most.
  EXPECT_LE(visible_unknown_area(map.view(), Vec2(0.875, 1.125), 0.3, 72), 3 * 0.0625);
  EXPECT_GT(visible_unknown_area(map.view(), Vec2(0.875, 1.125), 0.3, 72), 0.0);
}

TEST(GlobalGoal, MaximisesNewAreaPerCost) {
  const auto open = corridor_and_closet(false);
  const auto cl = frontiers(open.view());
  ASSERT_EQ(cl.size(), 2u);  // the door and the open end
  // Nearest-frontier choice (with its size bonus) takes the closet, 0.5 m away.
  const auto nearest = choose_frontier(cl, kRobot, open.view());
  ASSERT_TRUE(nearest);
  EXPECT_NEAR(nearest->target.y(), 1.125, 1e-12);
  // The global goal weighs what each frontier shows: the closet's 0.375 m^2 over 0.5 m + 1 m
  // against the open end's ~5 m^2 over 3 m + 1 m.
  const auto scores = score_global_goals(cl, kRobot, open.view());
  const auto goal = choose_global_goal(cl, kRobot, open.view());
  ASSERT_TRUE(goal);
  EXPECT_NEAR(goal->target.x(), 3.875, 1e-12);  // cell (15, 2), the open end's passable cell
  EXPECT_NEAR(goal->target.y(), 0.625, 1e-12);
  EXPECT_NEAR(goal->path_length, 3.0, 1e-9);    // 12 cells straight along the corridor
  // The unknown block right of the corridor is 8 x 10 cells (5 m^2); nearly all of it is in view.
  EXPECT_GT(goal->new_area, 4.0);
  EXPECT_LE(goal->new_area, 5.0);
  for (const GlobalGoal& g : scores) {
    EXPECT_NEAR(g.score, g.new_area / (g.path_length + 1.0), 1e-12);
    EXPECT_LE(g.score, goal->score);
  }
  // Close the end to a 3-cell pocket: now the closet gives more per metre and wins.
  const auto closed = corridor_and_closet(true);
  const auto goal2 = choose_global_goal(frontiers(closed.view()), kRobot, closed.view());
  ASSERT_TRUE(goal2);
  EXPECT_NEAR(goal2->target.x(), 0.875, 1e-12);
  EXPECT_NEAR(goal2->target.y(), 1.125, 1e-12);
  EXPECT_NEAR(goal2->path_length, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(goal2->new_area, 6 * 0.0625);
}

// A straight corridor (iy 1..3) explored from ix 4 to 20, unknown 4 columns beyond each end: two
// frontiers of equal size and equal path length from the middle cell (12, 2).
test::RobotMap two_ended_corridor() {
  std::vector<std::string> rows(5, std::string(25, '?'));
  auto set = [&](int ix, int iy, char c) {
    rows[static_cast<std::size_t>(4 - iy)][static_cast<std::size_t>(ix)] = c;
  };
  for (int ix = 0; ix < 25; ++ix) {
    set(ix, 0, '#');
    set(ix, 4, '#');
    for (int iy = 1; iy <= 3; ++iy)
      if (ix >= 4 && ix <= 20) set(ix, iy, '.');
  }
  return test::RobotMap(rows);
}

TEST(GlobalGoal, TurnCostPrefersTheGoalAhead) {
  const auto map = two_ended_corridor();
  const auto cl = frontiers(map.view());
  ASSERT_EQ(cl.size(), 2u);
  GlobalGoalOptions turning;
  turning.turn_cost = 0.25 / deg2rad(10.0);
  for (const double heading : {0.0, kPi}) {
    const Pose2 robot{3.125, 0.625, heading};  // centre of cell (12, 2)
    // Without the turn cost both ends score the same (mirror images).
    const auto plain = score_global_goals(cl, robot, map.view());
    ASSERT_EQ(plain.size(), 2u);
    EXPECT_NEAR(plain[0].score, plain[1].score, 1e-12);
    // With it, the end behind pays pi rad of turning: the end ahead wins whichever way it faces.
    const auto scores = score_global_goals(cl, robot, map.view(), turning);
    const auto goal = choose_global_goal(cl, robot, map.view(), turning);
    ASSERT_TRUE(goal);
    EXPECT_EQ(goal->target.x() > robot.x, heading == 0.0) << "heading " << heading;
    for (const GlobalGoal& g : scores) {
      const Vec2 to = g.target - robot.position();
      const double turn = std::abs(angle_diff(std::atan2(to.y(), to.x()), heading));
      EXPECT_NEAR(g.score, g.new_area / (g.path_length + 1.0 + turning.turn_cost * turn), 1e-12);
    }
  }
}

TEST(GlobalGoal, SeenMaskCountsExploredCellsNotSeenYet) {
  const auto map = corridor_and_closet(false);
  const Vec2 door(0.875, 1.125);
  const double unknown = visible_unknown_area(map.view(), door, 3.2, 72);
  // Everything seen: only the unexplored cells count, as without a mask.
  std::vector<std::uint8_t> all(map.spec.size(), 1);
  EXPECT_DOUBLE_EQ(visible_unknown_area(map.view(), door, 3.2, 72, 0.5, &all), unknown);
  // Nothing seen: the explored corridor cells in view count too.
  std::vector<std::uint8_t> none(map.spec.size(), 0);
  const double unseen = visible_unknown_area(map.view(), door, 3.2, 72, 0.5, &none);
  EXPECT_GT(unseen, unknown + 1.0);
  // Seen everywhere but one explored cell in view (cell (3, 2), 0.5 m below the door's middle):
  // exactly one cell more.
  std::vector<std::uint8_t> one = all;
  one[map.spec.linear(GridIndex{3, 2})] = 0;
  EXPECT_DOUBLE_EQ(visible_unknown_area(map.view(), door, 3.2, 72, 0.5, &one), unknown + 0.0625);
}

TEST(GlobalGoal, NoneWhenNothingIsReachable) {
  const test::RobotMap map(std::vector<std::string>(6, "......"));
  EXPECT_FALSE(choose_global_goal(frontiers(map.view()), Pose2{0.3, 0.3, 0.0}, map.view()));
}

}  // namespace
}  // namespace wdt
