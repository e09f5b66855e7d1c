#include "wdt/mapping/scan_matcher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

namespace wdt {
namespace {

// The fan of a 64-beam, 90 deg, 3.2 m sensor in an empty rectangular room [0, 6] x [0, 4] with a
// 1 x 1 m pillar at [3.5, 4.5] x [1.5, 2.5]: exact ray-box distances, so the test needs no scene.
DepthScan room_scan(const Pose2& pose) {
  DepthScan scan;
  scan.max_range = 3.2;
  const auto slab = [](double o, double d, double lo, double hi, double& t0, double& t1) {
    if (std::abs(d) < 1e-12) return o >= lo && o <= hi;
    double a = (lo - o) / d, b = (hi - o) / d;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    return t0 <= t1;
  };
  for (int i = 0; i < 64; ++i) {
    const double rel = -0.25 * kPi + i * 0.5 * kPi / 63;
    const double dx = std::cos(pose.phi + rel), dy = std::sin(pose.phi + rel);
    // Inside the room: the exit distance of the outer box.
    double t = std::numeric_limits<double>::infinity();
    t = std::min(t, dx > 0 ? (6.0 - pose.x) / dx : dx < 0 ? -pose.x / dx : t);
    t = std::min(t, dy > 0 ? (4.0 - pose.y) / dy : dy < 0 ? -pose.y / dy : t);
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    if (slab(pose.x, dx, 3.5, 4.5, t0, t1) && slab(pose.y, dy, 1.5, 2.5, t0, t1) && t0 > 0.0)
      t = std::min(t, t0);
    scan.add(rel, std::min(t, scan.max_range), t <= scan.max_range);
  }
  return scan;
}

GridSpec room_area() {
  GridSpec s;
  s.origin = Vec2(-1.0, -1.0);
  s.cell = 0.25;
  s.width = 32;
  s.height = 24;
  return s;
}

// The fan of the same sensor along one straight wall y = 0 (infinite, nothing else in range).
DepthScan wall_scan(const Pose2& pose) {
  DepthScan scan;
  scan.max_range = 3.2;
  for (int i = 0; i < 64; ++i) {
    const double rel = -0.25 * kPi + i * 0.5 * kPi / 63;
    const double dy = std::sin(pose.phi + rel);
    const double t = dy < 0.0 ? -pose.y / dy : std::numeric_limits<double>::infinity();
    scan.add(rel, std::min(t, scan.max_range), t <= scan.max_range);
  }
  return scan;
}

// Walks 40 forwards of 0.25 m along the wall, 1 m from it, with exact odometry (dead reckoning has
// no error here); returns the estimate's final offset from the truth (position, heading).
std::pair<double, double> walk_along_wall(const ScanMatcherOptions& options) {
  ScanMatcher m(options);
  GridSpec area;
  area.origin = Vec2(-1.0, -2.0);
  area.cell = 0.25;
  area.width = 60;
  area.height = 16;
  m.reset(area);
  Pose2 truth{0.0, 1.0, 0.0};
  m.add(truth, wall_scan(truth));
  Pose2 estimate = truth;
  for (int k = 0; k < 40; ++k) {
    truth.x += 0.25;
    estimate = m.correct(Pose2{estimate.x + 0.25 * std::cos(estimate.phi),
                               estimate.y + 0.25 * std::sin(estimate.phi), estimate.phi},
                         wall_scan(truth));
  }
  return {(estimate.position() - truth.position()).norm(), std::abs(angle_diff(estimate.phi, truth.phi))};
}

TEST(ScanMatcher, DoesNotSlideAlongOneStraightWall) {
  // The plain matcher (hits as dots, no prior, no degeneracy test: the defaults) pulls each fan
  // back onto the dots of the one before: it slides along the wall.
  const auto [old_pos, old_phi] = walk_along_wall(ScanMatcherOptions{});
  EXPECT_GT(old_pos, 0.5);
  // Joined hits and the degeneracy test: within 2 cm and 0.5 deg of dead reckoning.
  ScanMatcherOptions joined;
  joined.join_gap = 0.25;
  joined.min_constraint = 0.1;
  const auto [pos, phi] = walk_along_wall(joined);
  EXPECT_LT(pos, 0.02);
  EXPECT_LT(phi, deg2rad(0.5));
  // The motion prior alone (dots) slides less than half as far.
  ScanMatcherOptions prior;
  prior.prior_weight = 1.0;
  EXPECT_LT(walk_along_wall(prior).first, 0.5 * old_pos);
}

TEST(ScanMatcher, OneWallLeavesOnlyTheDirectionAlongItUnconstrained) {
  const ScanMatcher m;
  const Eigen::Matrix3d info = m.constraint(Pose2{2.0, 1.0, 0.3}, wall_scan(Pose2{2.0, 1.0, 0.3}));
  // Every normal is (0, +-1): no information along x, none coupling x with the others.
  EXPECT_NEAR(info(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(info(0, 1), 0.0, 1e-9);
  EXPECT_NEAR(info(0, 2), 0.0, 1e-9);
  // Across the wall: one unit per hit with a neighbour (all hits here).
  int hits = 0;
  const DepthScan scan = wall_scan(Pose2{2.0, 1.0, 0.3});
  for (std::size_t i = 0; i < scan.size(); ++i) hits += scan.hit[i] != 0;
  EXPECT_NEAR(info(1, 1), hits, 1e-9);
  // Heading: a hit at x along the wall moves by dphi * (x - 2) across it.
  EXPECT_GT(info(2, 2), 1.0);
}

TEST(ScanMatcher, PullsADriftedEstimateBackOntoTheMap) {
  ScanMatcher m;
  m.reset(room_area());
  // Three fans from known poses build the reference (the robot's start, turning on the spot).
  for (const double phi : {0.0, 0.4, -0.4}) m.add(Pose2{1.5, 2.0, phi}, room_scan(Pose2{1.5, 2.0, phi}));
  // The robot moved; odometry says 3 deg and 4 cm off where it is.
  const Pose2 truth{1.75, 2.0, 0.1};
  const Pose2 estimate{truth.x + 0.04, truth.y - 0.025, truth.phi + deg2rad(3.0)};
  const DepthScan scan = room_scan(truth);
  const Pose2 fixed = m.correct(estimate, scan);
  EXPECT_EQ(m.corrections(), 1);
  EXPECT_LT(std::abs(angle_diff(fixed.phi, truth.phi)), deg2rad(0.8));
  EXPECT_LT((fixed.position() - truth.position()).norm(), 0.03);
  // The fan fits better where the matcher put it than where odometry did.
  EXPECT_GT(m.score(fixed, scan), m.score(estimate, scan));
}

TEST(ScanMatcher, AStandingRobotIsOnlyTurned) {
  ScanMatcher m;
  m.reset(room_area());
  const Pose2 start{1.5, 2.0, 0.0};
  m.add(start, room_scan(start));
  // The first correct() has no previous pose: it may shift. Give it the exact pose.
  const Pose2 p0 = m.correct(start, room_scan(start));
  EXPECT_NEAR(p0.x, start.x, 1e-12);
  // A turn on the spot (same position as the last result) with a heading error: the heading is
  // corrected, the position stays exactly where it was even though it is off by 3 cm.
  const Pose2 truth{1.53, 2.0, 0.2};
  const Pose2 estimate{p0.x, p0.y, truth.phi - deg2rad(2.25)};
  const Pose2 fixed = m.correct(estimate, room_scan(truth));
  EXPECT_EQ(fixed.x, p0.x);
  EXPECT_EQ(fixed.y, p0.y);
  EXPECT_LT(std::abs(angle_diff(fixed.phi, truth.phi)), deg2rad(1.6));
}

TEST(ScanMatcher, LeavesTheEstimateWhereNothingMatches) {
  ScanMatcher m;
  m.reset(room_area());
  const Pose2 estimate{1.5, 2.0, 0.3};
  // Empty reference (new ground): the estimate comes back unchanged, and the fan is added.
  const DepthScan scan = room_scan(Pose2{1.55, 2.0, 0.25});
  const Pose2 out = m.correct(estimate, scan);
  EXPECT_EQ(out.x, estimate.x);
  EXPECT_EQ(out.y, estimate.y);
  EXPECT_EQ(out.phi, estimate.phi);
  EXPECT_EQ(m.corrections(), 0);
  EXPECT_GT(m.score(estimate, scan), 0.5 * 64 * 0.5);
  // Too few hits to hold on to (a fan into open space): unchanged too.
  DepthScan sparse;
  for (int i = 0; i < 5; ++i) sparse.add(0.1 * i, 1.0, true);
  for (int i = 0; i < 59; ++i) sparse.add(0.5 + 0.01 * i, 3.2, false);
  const Pose2 out2 = m.correct(Pose2{1.6, 2.0, 0.3}, sparse);
  EXPECT_EQ(out2.x, 1.6);
  EXPECT_EQ(out2.phi, 0.3);
}

}  // namespace
}  // namespace wdt
