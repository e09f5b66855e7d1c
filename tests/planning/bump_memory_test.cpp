// BumpMemory: a bump blocks forwards from the same spot within its cone, and only there.
#include <gtest/gtest.h>

#include "wdt/planning/bump_memory.hpp"

namespace wdt {
namespace {

TEST(BumpMemory, BlocksTheBumpedHeadingFromTheSameSpotOnly) {
  BumpMemory m(0.125, deg2rad(30.0));
  EXPECT_FALSE(m.blocks(Pose2{1.0, 2.0, 0.5}));
  m.add(Pose2{1.0, 2.0, 0.5});
  // The same spot: the bumped heading and 20 deg either side stay blocked; 40 deg off is free.
  EXPECT_TRUE(m.blocks(Pose2{1.0, 2.0, 0.5}));
  EXPECT_TRUE(m.blocks(Pose2{1.05, 2.0, 0.5 + deg2rad(20.0)}));
  EXPECT_TRUE(m.blocks(Pose2{1.0, 2.05, 0.5 - deg2rad(20.0)}));
  EXPECT_FALSE(m.blocks(Pose2{1.0, 2.0, 0.5 + deg2rad(40.0)}));
  EXPECT_FALSE(m.blocks(Pose2{1.0, 2.0, 0.5 - deg2rad(40.0)}));
  // Headings wrap: a bump at 179 deg blocks -179 deg.
  m.add(Pose2{1.0, 2.0, deg2rad(179.0)});
  EXPECT_TRUE(m.blocks(Pose2{1.0, 2.0, deg2rad(-179.0)}));
  // Elsewhere nothing is blocked, and moving away forgets the spot.
  EXPECT_FALSE(m.blocks(Pose2{1.3, 2.0, 0.5}));
  m.forget_far_from(Pose2{1.1, 2.0, 0.0});
  EXPECT_EQ(m.size(), 2u);
  m.forget_far_from(Pose2{1.3, 2.0, 0.0});
  EXPECT_EQ(m.size(), 0u);
  EXPECT_FALSE(m.blocks(Pose2{1.0, 2.0, 0.5}));
}

}  // namespace
}  // namespace wdt
