#include "wdt/policy/explorer.hpp"

#include <cassert>
#include <cmath>

namespace wdt {

LocalPlannerOptions navigator_planner_options() {
  LocalPlannerOptions o;
  o.goal_snap_radius = 0.5;
  o.replan_every = 6;
  return o;
}

MapView robot_map_view(const RobotView& view) {
  assert(view.occupancy_map() != nullptr && "exploration needs mapping on");
  return MapView::from_buffer(view.occupancy_map()->spec(), view.map());
}

std::optional<Action> GoalWalker::next(RobotView& view) {
  if (!goal_) return std::nullopt;
  if (view.collided()) planner_.report_collision(view.estimated_pose());
  const PlannerDecision d = planner_.next_action(view.estimated_pose(), robot_map_view(view), *goal_, view.config().steps);
  if (d.status != PlannerStatus::kAct) {
    goal_.reset();
    return std::nullopt;
  }
  ++steps_;
  return d.action;
}

void FrontierExplorer::reset(std::uint64_t seed) {
  walker_.reset();
  rng_ = Rng(seed);
  searches_ = 0;
}

Action FrontierExplorer::next(RobotView& view) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    // Keep walking to the chosen frontier while it is one (re-choosing on a timer made the robot
    // swing between two frontiers of similar score); a random excursion goal is kept until reached.
    if (walker_.has_goal() && walker_.steps_on_goal() >= replan_every_) {
      if (!excursion_ && !near_frontier(robot_map_view(view), walker_.goal())) walker_.clear();
      else if (walker_.steps_on_goal() >= 8 * replan_every_) walker_.clear();  // stuck on it
    }
    if (!walker_.has_goal()) {
      excursion_ = false;
      ++searches_;
      const MapView map = robot_map_view(view);
      const auto clusters = frontiers(map);
      const auto choice = choose_frontier(clusters, view.estimated_pose(), map);
      if (choice) {
        walker_.set_goal(choice->target);
      } else {
        // Nothing left to explore (or nothing seen yet): a random 2 m excursion.
        const double h = rng_.uniform(-kPi, kPi);
        const Pose2& p = view.estimated_pose();
        walker_.set_goal(Vec2(p.x + 2.0 * std::cos(h), p.y + 2.0 * std::sin(h)));
        excursion_ = true;
      }
    }
    if (auto a = walker_.next(view)) return *a;
  }
  // Blocked twice in a row: turn on the spot, which also refreshes the depth fan.
  return rng_.uniform() < 0.5 ? Action::kLeft : Action::kRight;
}

}  // namespace wdt
