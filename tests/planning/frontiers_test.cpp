#include "wdt/planning/frontiers.hpp"

#include <gtest/gtest.h>

#include "planning/robot_map.hpp"

namespace wdt {
namespace {

// 10 x 10: columns 0..4 explored free except an obstacle at (4, 5); columns 5..9 unexplored
// except an isolated explored cell at (8, 8).
test::RobotMap half_explored() {
  std::vector<std::string> rows(10, ".....?????");
  rows[9 - 5][4] = '#';
  rows[9 - 8][8] = '.';
  return test::RobotMap(rows);
}

TEST(Frontiers, ClustersOfAHandMadeMap) {
  const auto map = half_explored();
  const auto cl = frontiers(map.view());
  // Column 4 minus the obstacle splits into iy 0..4 and iy 6..9 (not 8-adjacent); (8, 8) alone.
  ASSERT_EQ(cl.size(), 3u);
  EXPECT_EQ(cl[0].size(), 5u);
  EXPECT_EQ(cl[1].size(), 4u);
  EXPECT_EQ(cl[2].size(), 1u);
  EXPECT_NEAR(cl[0].centroid.x(), 1.125, 1e-12);
  EXPECT_NEAR(cl[0].centroid.y(), 0.625, 1e-12);  // mean iy 2 -> (2 + 0.5) * 0.25
  EXPECT_NEAR(cl[1].centroid.y(), 2.0, 1e-12);    // mean iy 7.5
  EXPECT_EQ(cl[2].cells.front(), (GridIndex{8, 8}));
  for (const auto& c : cl)
    for (const auto& g : c.cells) EXPECT_TRUE(g.ix == 4 || g.ix == 8);  // interior cells are not frontier
}

TEST(Frontiers, NoFrontierWhenAllExplored) {
  const test::RobotMap map(std::vector<std::string>(6, "......"));
  EXPECT_TRUE(frontiers(map.view()).empty());
  EXPECT_FALSE(choose_frontier({}, Pose2{}, map.view()));
}

TEST(Frontiers, ChoiceByPathCostWithSizeBonus) {
  const auto map = half_explored();
  const auto cl = frontiers(map.view());
  // From cell (1, 1): cluster 0 is 3 cells away (0.75 - 0.1 * 5 = 0.25), cluster 1's nearest
  // passable cell (4, 7) is 3 diagonals + 3 straights (1.81 - 0.4); cluster 2 is too small.
  auto c = choose_frontier(cl, Pose2{0.375, 0.375, 0.0}, map.view());
  ASSERT_TRUE(c);
  EXPECT_EQ(c->cluster, 0u);
  EXPECT_NEAR(c->cost, 0.75, 1e-9);
  EXPECT_NEAR(c->score, 0.25, 1e-9);
  EXPECT_NEAR(c->target.x(), 1.125, 1e-12);
  EXPECT_NEAR(c->target.y(), 0.375, 1e-12);
  // From cell (1, 9): cluster 1's (4, 9) is 0.75 away (score 0.35); cluster 0's nearest passable
  // cell is (4, 3), since (4, 4) is inflated by the obstacle: far worse.
  c = choose_frontier(cl, Pose2{0.375, 2.375, 0.0}, map.view());
  ASSERT_TRUE(c);
  EXPECT_EQ(c->cluster, 1u);
  EXPECT_NEAR(c->score, 0.35, 1e-9);
  // Euclidean metric from (1, 1) picks cluster 0 too, at the straight-line distance.
  FrontierChoiceOptions eu;
  eu.metric = FrontierMetric::kEuclidean;
  c = choose_frontier(cl, Pose2{0.375, 0.375, 0.0}, map.view(), eu);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->cluster, 0u);
  EXPECT_NEAR(c->cost, 0.75, 1e-9);
}

}  // namespace
}  // namespace wdt
