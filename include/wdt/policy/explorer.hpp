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

/// Local-planner options the navigators walk with: a subgoal in an (inflated) obstacle moves to
/// the nearest free cell within 0.5 m, and A* re-plans only when the path is invalidated or every
/// 6 calls (docs/planning.md "Local planner": the map changes little per step).
LocalPlannerOptions navigator_planner_options();

/// Walks primitive actions toward a goal with the local planner; counts steps per goal.
class GoalWalker {
 public:
  GoalWalker() : planner_(navigator_planner_options()) {}
  explicit GoalWalker(const LocalPlannerOptions& options) : planner_(options) {}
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
  /// Frontier searches run since the last reset (for profiling and tests).
  int frontier_searches() const { return searches_; }

 private:
  GoalWalker walker_;
  Rng rng_;
  int replan_every_ = 12;  ///< primitive actions between checks that the goal is still a frontier
  int searches_ = 0;
  bool excursion_ = false;  ///< the goal is a random excursion, not a frontier
};

}  // namespace wdt
