#pragma once
/// Frontier exploration on the robot's own map (shared by WAN in 2+-NLOS and by V-SLAM): choose
/// a frontier, walk to it with the local planner, re-choose when it is reached, blocked or stale.
#include <optional>

#include "wdt/core/rng.hpp"
#include "wdt/planning/frontiers.hpp"
#include "wdt/planning/local_planner.hpp"
#include "wdt/policy/navigator.hpp"

namespace wdt {

/// The robot's map as a planning view (mapping must be on).
MapView robot_map_view(const RobotView& view);

/// Walks primitive actions toward a goal with the local planner; counts steps per goal.
class GoalWalker {
 public:
  void reset() {
    planner_.reset();
    goal_.reset();
    steps_ = 0;
  }
  void set_goal(const Vec2& goal) {
    goal_ = goal;
    steps_ = 0;
  }
  void clear() { goal_.reset(); }
  bool has_goal() const { return goal_.has_value(); }
  const Vec2& goal() const { return *goal_; }
  int steps_on_goal() const { return steps_; }
  /// Next action toward the goal, or nullopt when reached or blocked (the goal is then cleared).
  std::optional<Action> next(RobotView& view);
  LocalPlanner& planner() { return planner_; }

 private:
  LocalPlanner planner_;
  std::optional<Vec2> goal_;
  int steps_ = 0;
};

class FrontierExplorer {
 public:
  /// seed: for the random heading used when no frontier is left.
  void reset(std::uint64_t seed);
  /// Next exploration action.
  Action next(RobotView& view);
  GoalWalker& walker() { return walker_; }

 private:
  GoalWalker walker_;
  Rng rng_;
  int replan_every_ = 12;
};

}  // namespace wdt
