#include "wdt/mapping/occupancy_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "wdt/core/error.hpp"

namespace wdt {
namespace {

constexpr double kSensorZ = 1.0;

// A 90 deg fan of n beams (as the simulator's depth sensor) against the infinite wall x = wall_x
// (odometry frame), robot at the origin looking along +x: range = wall_x / cos(angle).
DepthScan wall_scan(double wall_x, int n = 64, double max_range = 3.2) {
  DepthScan s;
  s.max_range = max_range;
  for (int i = 0; i < n; ++i) {
    const double a = deg2rad(-45.0 + 90.0 * i / (n - 1));
    const double r = wall_x / std::cos(a);
    s.add(a, r, r <= max_range);
  }
  return s;
}

float obstacle(const std::vector<float>& m, int ix, int iy) { return m[static_cast<std::size_t>(iy * 96 + ix)]; }
float explored(const std::vector<float>& m, int ix, int iy) {
  return m[96 * 96 + static_cast<std::size_t>(iy * 96 + ix)];
}

TEST(OccupancyMap, StartIsAtTheCentreCell) {
  OccupancyMap map;
  const Pose2 start{3.0, -1.0, 0.7};
  map.reset(start);
  EXPECT_EQ(map.spec().width, 96);
  EXPECT_EQ(map.spec().cell_of(start.position()), (GridIndex{48, 48}));
  EXPECT_NEAR((map.spec().center({48, 48}) - start.position()).norm(), 0.0, 1e-12);
  // origin = start - 48.5 d
  EXPECT_NEAR(map.spec().origin.x(), 3.0 - 12.125, 1e-12);
  EXPECT_NEAR(map.spec().origin.y(), -1.0 - 12.125, 1e-12);
}

TEST(OccupancyMap, RejectsBadOptions) {
  OccupancyMapOptions o;
  o.resolution = 0.1;  // 0.25 / 0.1 = 2.5 voxels per cell
  EXPECT_THROW(OccupancyMap{o}, Error);
  o.resolution = -1.0;
  EXPECT_THROW(OccupancyMap{o}, Error);
}

class WallScan : public ::testing::TestWithParam<double> {};

TEST_P(WallScan, MarksWallOccupiedAndSpaceInFrontFree) {
  OccupancyMapOptions o;
  o.resolution = GetParam();
  OccupancyMap map(o);
  map.reset(Pose2{0.0, 0.0, 0.0});
  // Wall at x = 2.06: map cell ix = floor((2.06 + 12.125) / 0.25) = 56; robot in cell 48.
  map.insert_scan(Pose2{0.0, 0.0, 0.0}, wall_scan(2.06), kSensorZ);
  std::vector<float> m(2 * 96 * 96, -1.0f);
  map.project(m.data());
  // One hit from log-odds 0: p = prob_hit; one miss: p = prob_miss (OctoMap's sensor model).
  for (int iy : {44, 48, 52}) {  // y = -1, 0, +1 m
    EXPECT_NEAR(obstacle(m, 56, iy), 0.7, 1e-4) << "wall cell row " << iy;
    EXPECT_EQ(explored(m, 56, iy), 1.0f);
    EXPECT_EQ(explored(m, 57, iy), 0.0f) << "behind the wall is unseen";
    EXPECT_EQ(obstacle(m, 57, iy), 0.0f);
  }
  for (int ix = 48; ix <= 55; ++ix) {
    EXPECT_EQ(explored(m, ix, 48), 1.0f) << ix;
    EXPECT_NEAR(obstacle(m, ix, 48), 0.4, 1e-4) << ix;
  }
  EXPECT_EQ(explored(m, 52, 52), 1.0f);  // (1, 1): on the 45 deg edge of the fan
  EXPECT_EQ(explored(m, 48, 52), 0.0f);  // (0, 1): left of the robot, outside the fan
  EXPECT_EQ(explored(m, 44, 48), 0.0f);  // behind the robot

  // A second identical scan: two hits -> 0.7^2 / (0.7^2 + 0.3^2); two misses likewise.
  map.insert_scan(Pose2{0.0, 0.0, 0.0}, wall_scan(2.06), kSensorZ);
  map.project(m.data());
  EXPECT_NEAR(obstacle(m, 56, 48), 0.49 / 0.58, 1e-4);
  EXPECT_NEAR(obstacle(m, 52, 48), 0.16 / 0.52, 1e-4);
  // Voxels on beam 31 (angle -45 + 90 * 31 / 63 deg): the hit, and a point halfway along it.
  const double a31 = deg2rad(-45.0 + 90.0 * 31 / 63);
  EXPECT_NEAR(map.voxel_probability(Vec3(2.06, 2.06 * std::tan(a31), kSensorZ)),
              0.49 / 0.58, 1e-4);
  EXPECT_NEAR(map.voxel_probability(Vec3(1.0, 1.0 * std::tan(a31), kSensorZ)), 0.16 / 0.52, 1e-4);
  EXPECT_EQ(map.voxel_probability(Vec3(3.0, 0.0, kSensorZ)), -1.0);
}

INSTANTIATE_TEST_SUITE_P(Resolutions, WallScan, ::testing::Values(0.25, 0.125, 0.0625, 0.05));

TEST(OccupancyMap, RotatedPoseAndNoHitBeamsClearToMaxRange) {
  OccupancyMap map;
  map.reset(Pose2{0.0, 0.0, 0.0});
  // Robot looking along +y (phi = 90 deg); every beam sees nothing within 3.2 m.
  DepthScan s;
  for (int i = 0; i < 32; ++i) s.add(deg2rad(-45.0 + 90.0 * i / 31), 0.0, false);
  map.insert_scan(Pose2{0.0, 0.0, kPi / 2}, s, kSensorZ);
  std::vector<float> m(2 * 96 * 96, 0.0f);
  map.project(m.data());
  // Straight ahead (+y): y up to 3.2 m is cleared except the end voxel; cell iy covers
  // [-12.125 + 0.25 iy, ...): y = 3.0 is iy 60, y = 3.3 is iy 61.
  for (int iy = 48; iy <= 60; ++iy) {
    EXPECT_EQ(explored(m, 48, iy), 1.0f) << iy;
    EXPECT_NEAR(obstacle(m, 48, iy), 0.4, 1e-4) << iy;
  }
  EXPECT_EQ(explored(m, 48, 61), 0.0f);
  EXPECT_EQ(explored(m, 56, 48), 0.0f);  // +x is now to the robot's right, outside the fan
  for (float v : std::vector<float>(m.begin(), m.begin() + 96 * 96)) EXPECT_LT(v, 0.5f);
}

TEST(OccupancyMap, IncrementalProjectionEqualsFullProjection) {
  for (double res : {0.125, 0.05}) {
    OccupancyMapOptions o;
    o.resolution = res;
    OccupancyMap map(o);
    map.reset(Pose2{0.5, 0.5, 0.0});
    std::vector<float> inc(2 * 96 * 96, 0.0f), full(2 * 96 * 96, 0.0f);
    const Pose2 poses[] = {{0.5, 0.5, 0.0}, {1.0, 0.6, 0.3}, {1.2, 0.9, 1.6}, {0.4, 1.5, -2.5},
                           {-0.3, 0.2, 3.1}};
    for (const Pose2& p : poses) {
      // A wall 2.06 m ahead of each pose, seen from that pose.
      map.insert_scan(p, wall_scan(2.06), kSensorZ);
      EXPECT_GT(map.touched_cells().size(), 20u);
      map.project_incremental(inc.data());
      map.project(full.data());
      ASSERT_EQ(inc, full) << "res " << res;
    }
  }
}

TEST(OccupancyMap, ResetEmptiesTheMapAndSensorHeightIsLatched) {
  OccupancyMap map;
  map.reset(Pose2{});
  map.insert_scan(Pose2{}, wall_scan(2.06), kSensorZ);
  EXPECT_THROW(map.insert_scan(Pose2{}, wall_scan(2.06), 0.5), Error);
  DepthScan bad = wall_scan(2.06);
  bad.hit.pop_back();
  EXPECT_THROW(map.insert_scan(Pose2{}, bad, kSensorZ), Error);
  map.reset(Pose2{});
  std::vector<float> m(2 * 96 * 96, 1.0f);
  map.project(m.data());
  for (float v : m) ASSERT_EQ(v, 0.0f);
  EXPECT_EQ(map.leaf_count(), 0u);
  map.insert_scan(Pose2{}, wall_scan(2.06), 0.5);  // a new episode may use another height
}

}  // namespace
}  // namespace wdt
