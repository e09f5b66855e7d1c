#pragma once
/// V-SLAM, the vision baseline (docs/planning.md "V-SLAM"): it looks around on the spot, explores
/// its own OctoMap map by frontiers, and looks with the camera every few actions. Once the
/// detector sees the target, the target's position (odometry frame) comes from the bearing and
/// range, refreshed on every re-sighting, and the robot goes there directly: straight at it while
/// the map holds no obstacle on the line, around obstacles with the local planner otherwise. It
/// uses no wireless input.
#include <optional>
#include <vector>

#include "wdt/mapping/scan_matcher.hpp"
#include "wdt/planning/global_goal.hpp"
#include "wdt/planning/bump_memory.hpp"
#include "wdt/policy/explorer.hpp"

namespace wdt {

struct VslamOptions {
  int look_every = 8;             ///< at most this many actions between frames while exploring ...
  int look_min_gap = 2;           ///< ... at least this many, and a frame as soon as the camera's
  double look_unseen = 1.0;       ///< wedge would show this much area (m^2) it has not seen yet
  double view_range = 8.0;        ///< m: what a frame counts as seen (the target is found this far)
  int view_rays = 24;             ///< columns of a frame marked seen (and rays of the wedge test)
  int look_every_approach = 4;    ///< while going to a sighted target ...
  int look_every_near = 2;        ///< ... and within near_range of it
  double near_range = 1.5;        ///< m
  int look_around_turns = 36;     ///< a look-around: one full turn of 10 deg steps ...
  int look_around_every = 3;      ///< ... with a frame every 3 turns (30 deg; the camera sees 79 deg)
  double line_margin = 0.3;       ///< m before the target where the straight line need not be free
  int approach_escapes = 40;      ///< escape steps toward a target the planner sees no way to
  double escape_room = 0.5;       ///< m of depth fan ahead that an escape walks into
  int global_period = 25;         ///< actions between global-goal choices (Active Neural SLAM's)
  double dead_goal_radius = 0.5;  ///< m: frontier cells this near a goal that failed are not chosen again
  /// The global goal's cost counts turning toward the goal like walking (1.43 m per rad: one
  /// 10 deg turn = one 0.25 m step), so a goal behind the robot pays for turning around.
  GlobalGoalOptions global = [] {
    GlobalGoalOptions g;
    g.turn_cost = 0.25 / deg2rad(10.0);
    g.view_range = 5.0;  // the camera sees farther than the 3.2 m depth fan
    return g;
  }();
  double lookahead = 2.5;        ///< m, the walkers' line-of-sight waypoint (fewer zig-zag turns)
  double miss_tolerance = 0.12;  ///< m, LocalPlannerOptions::miss_tolerance of the walkers
  bool localize = true;          ///< correct the odometry by scan matching (ScanMatcher)
  ScanMatcherOptions matcher;
};

class VslamNavigator final : public Navigator {
 public:
  explicit VslamNavigator(VslamOptions options = {});
  const std::string& name() const override { return name_; }
  static constexpr bool kNeedsMap = true;  ///< the world builds the OctoMap map every step
  void reset(const TaskContext& context, RobotView& view) override;
  NavCommand act(RobotView& view) override;
  NavMode mode() const override { return mode_; }
  int replans() const override { return searches_; }
  /// The current global goal (odometry frame), if any.
  const std::optional<Vec2>& global_goal() const { return goal_; }
  /// The estimated target position (odometry frame), once seen.
  const std::optional<Vec2>& target_estimate() const { return target_; }
  /// Estimates the scan matcher moved this episode.
  int corrections() const { return matcher_.corrections(); }

 private:
  /// One camera frame; a detection replaces the target estimate.
  void sighting(RobotView& view);
  /// One step on the depth fan alone, where the planner sees no way: turn toward `toward` (rad,
  /// relative) if given and off by more than half a turn, else forward into room, else turn to
  /// the roomier side.
  Action escape(RobotView& view, std::optional<double> toward);
  /// One action toward the target estimate.
  std::optional<Action> approach(RobotView& view);
  /// The straight line from the pose to the estimate (up to line_margin before it) crosses no
  /// obstacle cell of the map or of the walker's collision overlay.
  bool line_clear(RobotView& view, const Vec2& from, const Vec2& to);
  std::string name_ = "vslam";
  VslamOptions options_;
  /// One exploration action toward the global goal, re-chosen every global_period actions, when
  /// reached or when the walker gives up on it.
  Action explore(RobotView& view);
  bool choose_goal(RobotView& view);
  /// Marks the map cells the last frame showed (up to each column's range, view_range at most).
  void mark_viewed(RobotView& view);
  /// Area (m^2) in the camera's field of view from the pose that no frame has shown yet, up to
  /// view_range or the first obstacle of the map.
  double unseen_in_view(RobotView& view) const;
  ScanMatcher matcher_;
  std::vector<std::uint8_t> viewed_;  ///< per map cell: a frame has shown it
  GoalWalker explore_walker_;
  std::optional<Vec2> goal_;  ///< the global goal (odometry frame)
  int goal_age_ = 0;          ///< actions since it was chosen
  int searches_ = 0;
  std::vector<Vec2> dead_goals_;  ///< goals reached or given up on without the frontier going away
  Rng rng_;
  GoalWalker goto_;
  NavMode mode_ = NavMode::kLookAround;
  std::optional<Vec2> target_;
  int since_look_ = 0;
  double last_look_phi_ = 0.0;  ///< estimated heading at the last frame, rad
  int spin_left_ = 0;           ///< turns left in the current look-around
  int last_turn_ = 0;           ///< +1 the last direct-approach action was kLeft, -1 kRight, 0 else
  int approach_escapes_ = 0;    ///< escape steps in a row while approaching
  bool walked_straight_ = false;  ///< the last approach action was the straight walk's
  std::optional<Vec2> bumped_at_;  ///< where the straight walk last bumped, until the robot moves on
  BumpMemory escape_bumps_ = BumpMemory::for_steps(ActionSteps{});  ///< the escape's bumped forwards
  int escape_turn_ = 0;              ///< +1 / -1: the escape's current turn direction, 0 none
  bool escaping_ = false;         ///< the last action came from escape()
};

}  // namespace wdt
