#include "wdt/planning/fewest_actions.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "planning/test_grids.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"

namespace wdt {
namespace {

using test::grid_from_rows;
using test::open_room;

int count_of(const std::optional<FewestActionsResult>& r) { return r ? r->count : -1; }
int count_action(const FewestActionsResult& r, Action a) {
  return static_cast<int>(std::count(r.actions.begin(), r.actions.end(), a));
}

TEST(Actions, SignConvention) {
  const Pose2 p{1.0, 2.0, 0.0};
  const Pose2 l = apply_action(p, Action::kLeft, ActionSteps{});
  EXPECT_NEAR(l.phi, deg2rad(10.0), 1e-12);  // left = counter-clockwise = +10 deg
  EXPECT_EQ(l.x, 1.0);
  EXPECT_NEAR(apply_action(p, Action::kRight, ActionSteps{}).phi, deg2rad(-10.0), 1e-12);
  const Pose2 f = apply_action(Pose2{1.0, 2.0, kPi / 2}, Action::kForward, ActionSteps{});
  EXPECT_NEAR(f.x, 1.0, 1e-12);
  EXPECT_NEAR(f.y, 2.25, 1e-12);  // forward along +y when facing 90 deg
  Pose2 q{0, 0, deg2rad(175.0)};
  q = apply_action(q, Action::kLeft, ActionSteps{});  // wraps to (-pi, pi]
  EXPECT_NEAR(q.phi, deg2rad(-175.0), 1e-12);
  EXPECT_EQ(action_char(Action::kForward), 'F');
}

// A one-cell corridor along x: 20 cells, start in cell 0 facing +x.
FloorGrid corridor() { return grid_from_rows({"...................."}); }

TEST(FewestActions, StraightCorridor) {
  const FloorGrid g = corridor();
  const Pose2 start{0.125, 0.125, 0.0};
  // 2.0 m ahead: ceil((2.0 - 0.5) / 0.25) = 6 forwards, no turn.
  const auto r = fewest_actions(g, start, Vec2(2.125, 0.125), ActionSteps{});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->count, 6);
  EXPECT_EQ(count_action(*r, Action::kForward), 6);
  // 2.1 m ahead: ceil(1.6 / 0.25) = 7.
  EXPECT_EQ(count_of(fewest_actions(g, start, Vec2(2.225, 0.125), ActionSteps{})), 7);
  // Already within 0.5 m: zero actions.
  EXPECT_EQ(count_of(fewest_actions(g, start, Vec2(0.5, 0.125), ActionSteps{})), 0);
}

TEST(FewestActions, TargetBehindNeeds18TurnsThenForwards) {
  const FloorGrid g = corridor();
  const Pose2 start{2.625, 0.125, 0.0};  // cell 10, facing +x; the target is 2.0 m behind
  const auto r = fewest_actions(g, start, Vec2(0.625, 0.125), ActionSteps{});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->count, 18 + 6);
  EXPECT_EQ(count_action(*r, Action::kForward), 6);
  EXPECT_TRUE(replay_reaches(g, start, Vec2(0.625, 0.125), r->actions, ActionSteps{}, 0.5));
  // In an open room too: turning 17 or 16 steps and driving 6 misses the 0.5 m disk
  // (e.g. 6 F at 170 deg ends 0.58 m away), so 18 + 6 stays optimal.
  const FloorGrid room = open_room(30);
  const Pose2 s2{4.0, 4.0, 0.0};
  EXPECT_EQ(count_of(fewest_actions(room, s2, Vec2(2.0, 4.0), ActionSteps{})), 24);
}

TEST(FewestActions, TargetToTheLeftInAnOpenRoom) {
  // Target 2 m to the left: 9 L + 6 F (all steps along 90 deg) or 8 L + 7 F (80 deg ends
  // 0.41 m away); 7 turns leave it 0.70 m away after 7 F, so the minimum is 15.
  const FloorGrid room = open_room(30);
  const Pose2 start{4.0, 4.0, 0.0};
  const auto r = fewest_actions(room, start, Vec2(4.0, 6.0), ActionSteps{});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->count, 15);
  EXPECT_TRUE(replay_reaches(room, start, Vec2(4.0, 6.0), r->actions, ActionSteps{}, 0.5));
}

TEST(FewestActions, LShapedCorridor) {
  // One-cell corridor: along x from cell (0,0) to (8,0), then up column 8 to (8,8).
  std::vector<std::string> rows(9, std::string(9, ' '));
  for (int iy = 0; iy < 9; ++iy) rows[static_cast<std::size_t>(8 - iy)][8] = '.';
  rows[8] = ".........";
  const FloorGrid g = grid_from_rows(rows);
  const Pose2 start{0.125, 0.125, 0.0};
  const Vec2 target(2.125, 2.1);
  // 8 F to the corner cell's centre, 9 L to face +y, 6 F to y = 1.625 (0.475 m from the target);
  // no heading other than 0 or 90 deg fits the one-cell legs for long enough to save a step.
  const auto r = fewest_actions(g, start, target, ActionSteps{});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->count, 8 + 9 + 6);
  EXPECT_TRUE(replay_reaches(g, start, target, r->actions, ActionSteps{}, 0.5));
  // A finer quantum finds the same count.
  FewestActionsOptions fine;
  fine.position_quantum = 0.01;
  EXPECT_EQ(count_of(fewest_actions(g, start, target, ActionSteps{}, fine)), 23);
}

TEST(FewestActions, UnreachableTarget) {
  const FloorGrid g = grid_from_rows({"..........#........."});
  EXPECT_FALSE(fewest_actions(g, Pose2{0.125, 0.125, 0.0}, Vec2(4.0, 0.125), ActionSteps{}));
  // A start inside an obstacle cannot move at all.
  EXPECT_FALSE(fewest_actions(g, Pose2{2.625, 0.125, 0.0}, Vec2(4.0, 0.125), ActionSteps{}));
  // Target just beyond the wall but within 0.5 m of a free cell before it: reachable.
  EXPECT_TRUE(fewest_actions(g, Pose2{0.125, 0.125, 0.0}, Vec2(2.9, 0.125), ActionSteps{}));
}

TEST(FewestActions, ReplayRejectsABadSequence) {
  const FloorGrid g = grid_from_rows({"..........#........."});
  const Pose2 start{0.125, 0.125, 0.0};
  std::vector<Action> through_wall(16, Action::kForward);
  EXPECT_FALSE(replay_reaches(g, start, Vec2(4.0, 0.125), through_wall, ActionSteps{}, 0.5));
  EXPECT_FALSE(replay_reaches(g, start, Vec2(2.0, 0.125), {}, ActionSteps{}, 0.5));
}

TEST(FewestActionsCache, MemoryAndDisk) {
  const FloorGrid g = corridor();
  const Pose2 start{0.125, 0.125, 0.0};
  const std::filesystem::path dir =
      std::filesystem::path(WDT_BINARY_DIR) / "test_tmp" / "fewest_actions_cache";
  std::filesystem::remove_all(dir);
  {
    FewestActionsCache cache(dir);
    EXPECT_EQ(count_of(cache.get(g, start, Vec2(2.125, 0.125), ActionSteps{})), 6);
    EXPECT_EQ(count_of(cache.get(g, start, Vec2(2.125, 0.125), ActionSteps{})), 6);
    EXPECT_EQ(cache.computed(), 1u);
    EXPECT_EQ(cache.hits(), 1u);
    EXPECT_EQ(count_of(cache.get(g, start, Vec2(9.0, 3.0), ActionSteps{})), -1);  // outside the grid
  }
  {
    FewestActionsCache cache(dir);  // a new process would read the files
    EXPECT_EQ(count_of(cache.get(g, start, Vec2(2.125, 0.125), ActionSteps{})), 6);
    EXPECT_EQ(count_of(cache.get(g, start, Vec2(9.0, 3.0), ActionSteps{})), -1);
    EXPECT_EQ(cache.computed(), 0u);
  }
  // A corrupted record (actions that do not reach the goal) is detected and recomputed.
  const auto key = fewest_actions_key(g, start, Vec2(2.125, 0.125), ActionSteps{}, {});
  write_file_atomic(dir / (hex64(key) + ".fewest"),
                    "wdt-fewest-actions 1\nkey " + hex64(key) + "\ncount 2\nactions FF\n");
  FewestActionsCache cache(dir);
  EXPECT_EQ(count_of(cache.get(g, start, Vec2(2.125, 0.125), ActionSteps{})), 6);
  EXPECT_EQ(cache.computed(), 1u);
  // Another grid content gives another key.
  const FloorGrid g2 = grid_from_rows({"..........#........."});
  EXPECT_NE(fewest_actions_key(g2, start, Vec2(2.125, 0.125), ActionSteps{}, {}), key);
}

// A forged record whose plan still replays (a detour: the oracle's NPL changed silently before)
// fails its checksum and is recomputed; so does a record whose checksum was recomputed but whose
// plan stops short of the goal on the true grid.
TEST(FewestActionsCache, ForgedRecordsAreRecomputed) {
  const FloorGrid g = corridor();
  const Pose2 start{0.125, 0.125, 0.0};
  const Vec2 target(2.125, 0.125);
  const std::filesystem::path dir =
      std::filesystem::path(WDT_BINARY_DIR) / "test_tmp" / "fewest_actions_forged";
  std::filesystem::remove_all(dir);
  {
    FewestActionsCache cache(dir);
    ASSERT_EQ(count_of(cache.get(g, start, target)), 6);
  }
  const auto key = fewest_actions_key(g, start, target, {});
  const std::filesystem::path file = dir / (hex64(key) + ".fewest");
  const std::string good = read_file(file);
  ASSERT_NE(good.find("count 6\nactions FFFFFF\n"), std::string::npos) << good;
  // Turn around twice on the spot first: 42 actions that replay to the goal.
  std::string forged = good;
  forged.replace(forged.find("count 6\nactions "), 17, "count 42\nactions " + std::string(36, 'L'));
  write_file_atomic(file, forged);
  EXPECT_TRUE(replay_reaches(
      g, start, target,
      [] {
        std::vector<Action> a(36, Action::kLeft);
        a.insert(a.end(), 6, Action::kForward);
        return a;
      }(),
      0.5));
  {
    FewestActionsCache cache(dir);
    EXPECT_EQ(count_of(cache.get(g, start, target)), 6);
    EXPECT_EQ(cache.computed(), 1u);
  }
  EXPECT_EQ(read_file(file), good);  // rewritten
  // A consistent checksum does not make a plan that stops short acceptable.
  const std::string body = std::string("wdt-fewest-actions 2\nkey ") + hex64(key) + "\ncount 2\nactions FF\n";
  write_file_atomic(file, body + "checksum " + hex64(hash64(body, 0x66657773u)) + "\n");
  {
    FewestActionsCache cache(dir);
    EXPECT_EQ(count_of(cache.get(g, start, target)), 6);
    EXPECT_EQ(cache.computed(), 1u);
  }
}

// A cache folder that cannot be written (here: a file) costs the disk copy, not the answer.
TEST(FewestActionsCache, UnwritableFolderStillAnswers) {
  const std::filesystem::path file =
      std::filesystem::path(WDT_BINARY_DIR) / "test_tmp" / "fewest_cache_is_a_file";
  std::filesystem::create_directories(file.parent_path());
  std::filesystem::remove_all(file);
  write_file_atomic(file, "not a folder\n");
  FewestActionsCache cache(file);
  EXPECT_EQ(count_of(cache.get(corridor(), Pose2{0.125, 0.125, 0.0}, Vec2(2.125, 0.125))), 6);
  EXPECT_EQ(count_of(cache.get(corridor(), Pose2{0.125, 0.125, 0.0}, Vec2(2.125, 0.125))), 6);
  EXPECT_EQ(cache.computed(), 1u);
}

TEST(FewestActions, OfficeFloorPathReplays) {
  const FloorGrid g = test::office_floor();
  const Pose2 start{2.0, 2.0, 0.0};
  const Vec2 target(22.0, 22.0);  // far corner, through several doors
  const auto r = fewest_actions(g, start, target, ActionSteps{});
  ASSERT_TRUE(r);
  EXPECT_TRUE(replay_reaches(g, start, target, r->actions, ActionSteps{}, 0.5));
  // At least the straight-line forwards: ceil((|d| - 0.5) / 0.25).
  EXPECT_GE(r->count, static_cast<int>(std::ceil(((target - start.position()).norm() - 0.5) / 0.25)));
}

}  // namespace
}  // namespace wdt
