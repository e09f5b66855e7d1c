#include "wdt/policy/vslam.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace wdt {

namespace {
LocalPlannerOptions walker_options(const VslamOptions& o) {
  LocalPlannerOptions p = navigator_planner_options();
  p.lookahead = o.lookahead;
  return p;
}
}  // namespace

VslamNavigator::VslamNavigator(VslamOptions options)
    : options_(options), matcher_(options.matcher), explore_walker_(walker_options(options)),
      goto_(walker_options(options)) {}

void VslamNavigator::reset(const TaskContext& context, RobotView& view) {
  rng_ = Rng(derive_seed({"vslam-explore", static_cast<std::int64_t>(context.seed)}));
  explore_walker_.reset();
  goal_.reset();
  goal_age_ = 0;
  searches_ = 0;
  dead_goals_.clear();
  goto_.reset();
  target_.reset();
  since_look_ = 0;
  last_look_phi_ = 0.0;
  last_turn_ = 0;
  if (std::getenv("WDT_NOLOC")) options_.localize = false;
  if (const char* e = std::getenv("WDT_TURNCOST")) options_.global.turn_cost = std::atof(e);
  if (const char* e = std::getenv("WDT_PERIOD")) options_.global_period = std::atoi(e);
  if (const char* e = std::getenv("WDT_LOOK")) { LocalPlannerOptions o = navigator_planner_options(); o.lookahead = std::atof(e); explore_walker_ = GoalWalker(o); goto_ = GoalWalker(o); }
  if (const char* e = std::getenv("WDT_SIGMA")) { options_.matcher.sigma = std::atof(e); matcher_ = ScanMatcher(options_.matcher); }
  if (const char* e = std::getenv("WDT_CELL")) { options_.matcher.cell = std::atof(e); matcher_ = ScanMatcher(options_.matcher); }
  if (const char* e = std::getenv("WDT_GAIN")) { options_.matcher.min_gain = std::atof(e); matcher_ = ScanMatcher(options_.matcher); }
  if (const char* e = std::getenv("WDT_MEAN")) { options_.matcher.min_mean = std::atof(e); matcher_ = ScanMatcher(options_.matcher); }
  if (options_.localize && view.occupancy_map() != nullptr) {
    // The first fan (taken at the known start) anchors the field; every later one is matched.
    matcher_.reset(view.occupancy_map()->spec());
    matcher_.add(view.estimated_pose(), view.depth_scan());
    view.set_localizer([this](const Pose2& estimate, const DepthScan& scan) { return matcher_.correct(estimate, scan); });
  }
  // Active Neural SLAM starts with a look around on the spot.
  spin_left_ = options_.look_around_turns;
  mode_ = NavMode::kLookAround;
}

void VslamNavigator::sighting(RobotView& view) {
  last_look_phi_ = view.estimated_pose().phi;
  since_look_ = 0;
  if (const auto det = view.look()) {
    const Pose2& p = view.estimated_pose();
    const double h = p.phi + det->bearing;
    // The latest sighting replaces the estimate: it is the nearest (range error grows with range)
    // and in the current odometry frame (drift since older ones does not enter).
    target_ = Vec2(p.x + det->range * std::cos(h), p.y + det->range * std::sin(h));
    goto_.set_goal(*target_);
    spin_left_ = 0;
  }
}

bool VslamNavigator::line_clear(RobotView& view, const Vec2& from, const Vec2& to) {
  const MapView map = robot_map_view(view);
  LocalPlanner& planner = goto_.planner();
  planner.bind(map);
  const Vec2 d = to - from;
  const double len = d.norm() - options_.line_margin;
  const double step = 0.25 * map.spec.cell;
  for (double s = step; s < len; s += step) {
    const GridIndex c = map.spec.cell_of(from + (s / d.norm()) * d);
    if (!map.spec.contains(c)) return true;  // beyond the map nothing is known to block
    if (planner.obstacle_cell(map, c)) return false;
  }
  return true;
}

std::optional<Action> VslamNavigator::approach(RobotView& view) {
  const Pose2& p = view.estimated_pose();
  if (view.collided()) goto_.planner().report_collision(p);
  // At the estimate without success: it was wrong (the caller looks again).
  if ((*target_ - p.position()).norm() <= goto_.planner().options().goal_tolerance) return std::nullopt;
  // Straight at it while the map holds nothing on the line: the camera saw the target, so the
  // line is free at camera height, and the planner's cell path would only add turns.
  if (line_clear(view, p.position(), *target_)) {
    const double err = angle_diff(std::atan2(target_->y() - p.y, target_->x() - p.x), p.phi);
    const double turn = view.config().steps.turn;
    // Hysteresis as the local planner: reversing the last turn needs a full turn step of error.
    const double left_band = last_turn_ < 0 ? turn : 0.5 * turn;
    const double right_band = last_turn_ > 0 ? turn : 0.5 * turn;
    if (err > left_band) {
      last_turn_ = 1;
      return Action::kLeft;
    }
    if (err < -right_band) {
      last_turn_ = -1;
      return Action::kRight;
    }
    last_turn_ = 0;
    return Action::kForward;
  }
  last_turn_ = 0;
  if (!goto_.has_goal()) goto_.set_goal(*target_);
  return goto_.next(view);
}

bool VslamNavigator::choose_goal(RobotView& view) {
  ++searches_;
  const MapView map = robot_map_view(view);
  std::vector<FrontierCluster> clusters = frontiers(map);
  if (!dead_goals_.empty()) {
    // Frontier cells near a goal that failed (reached while still a frontier, or no way there)
    // stay out of the choice: the same goal would fail again.
    const double r2 = options_.dead_goal_radius * options_.dead_goal_radius;
    for (FrontierCluster& c : clusters) {
      std::erase_if(c.cells, [&](const GridIndex& g) {
        const Vec2 p = map.spec.center(g);
        for (const Vec2& d : dead_goals_)
          if ((p - d).squaredNorm() <= r2) return true;
        return false;
      });
    }
    std::erase_if(clusters, [](const FrontierCluster& c) { return c.cells.empty(); });
  }
  const auto goal = choose_global_goal(clusters, view.estimated_pose(), map, options_.global);
  if (goal) {
    goal_ = goal->target;
  } else {
    // Nothing reachable to explore: a random 2 m excursion lets the fan see past what blocks.
    const double h = rng_.uniform(-kPi, kPi);
    const Pose2& p = view.estimated_pose();
    goal_ = Vec2(p.x + 2.0 * std::cos(h), p.y + 2.0 * std::sin(h));
  }
  explore_walker_.set_goal(*goal_);
  goal_age_ = 0;
  return goal.has_value();
}

Action VslamNavigator::explore(RobotView& view) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (!goal_ || goal_age_ >= options_.global_period) {
      const bool frontier = choose_goal(view);
      (void)frontier;
    }
    ++goal_age_;
    if (auto a = explore_walker_.next(view)) return *a;
    // Reached or given up: that place is done with; choose anew.
    dead_goals_.push_back(*goal_);
    goal_.reset();
  }
  return rng_.uniform() < 0.5 ? Action::kLeft : Action::kRight;
}

NavCommand VslamNavigator::act(RobotView& view) {
  const Pose2& p = view.estimated_pose();
  if (spin_left_ > 0) {
    // Looking around on the spot: a frame every look_around_every turns, until the target is seen.
    mode_ = NavMode::kLookAround;
    if ((options_.look_around_turns - spin_left_) % options_.look_around_every == 0) sighting(view);
    if (!target_) {
      --spin_left_;
      return NavCommand::primitive(Action::kLeft);
    }
  }
  // Look when the view has changed: after turning 30 deg since the last frame, or after a few
  // steps (forward moves change the view little); often near the estimate, where its error matters.
  int period = options_.look_every;
  if (target_) {
    period = (*target_ - p.position()).norm() < options_.near_range ? options_.look_every_near
                                                                    : options_.look_every_approach;
  }
  ++since_look_;
  if (since_look_ >= period || std::abs(angle_diff(p.phi, last_look_phi_)) >= deg2rad(30.0)) sighting(view);
  if (target_) {
    mode_ = NavMode::kApproach;
    if (auto a = approach(view)) return NavCommand::primitive(*a);
    // At the estimate without success, or no way there on the map: forget it and look around.
    target_.reset();
    goto_.clear();
    spin_left_ = options_.look_around_turns;
    mode_ = NavMode::kLookAround;
    sighting(view);
    if (!target_) {
      --spin_left_;
      return NavCommand::primitive(Action::kLeft);
    }
    mode_ = NavMode::kApproach;
    if (auto a = approach(view)) return NavCommand::primitive(*a);
    target_.reset();
  }
  mode_ = NavMode::kExplore;
  return NavCommand::primitive(explore(view));
}

}  // namespace wdt
