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

namespace {
// True while some cell within one cell of p is still a frontier cell (explored, free, 4-adjacent
// to an unexplored cell): the goal is worth walking on to.
bool still_frontier(const MapView& map, const Vec2& p) {
  const GridSpec& s = map.spec;
  const GridIndex g = s.cell_of(p);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const GridIndex c{g.ix + dx, g.iy + dy};
      if (!s.contains(c)) continue;
      const std::size_t i = s.linear(c);
      if (!map.is_explored(i) || map.obstacle[i] > 0.5f) continue;
      const GridIndex n[4] = {{c.ix + 1, c.iy}, {c.ix - 1, c.iy}, {c.ix, c.iy + 1}, {c.ix, c.iy - 1}};
      for (const GridIndex& k : n)
        if (s.contains(k) && !map.is_explored(s.linear(k))) return true;
    }
  }
  return false;
}
}  // namespace

Action FrontierExplorer::next(RobotView& view) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    // Keep walking to the chosen frontier while it is one (re-choosing on a timer made the robot
    // swing between two frontiers of similar score); a random excursion goal is kept until reached.
    if (walker_.has_goal() && walker_.steps_on_goal() >= replan_every_) {
      if (!excursion_ && !still_frontier(robot_map_view(view), walker_.goal())) walker_.clear();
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
