#include "wdt/policy/vslam.hpp"

#include <algorithm>
#include <cmath>

namespace wdt {

namespace {
LocalPlannerOptions walker_options(const VslamOptions& o) {
  LocalPlannerOptions p = navigator_planner_options();
  p.lookahead = o.lookahead;
  p.miss_tolerance = o.miss_tolerance;
  return p;
}
}  // namespace

VslamNavigator::VslamNavigator(VslamOptions options)
    : options_(options),
      matcher_(options.matcher),
      explore_walker_(walker_options(options)),
      goto_(walker_options(options)) {}

void VslamNavigator::reset(const TaskContext& context, RobotView& view) {
  rng_ = Rng(derive_seed({"vslam-explore", static_cast<std::int64_t>(context.seed)}));
  explore_walker_.reset();
  goal_.reset();
  goal_age_ = 0;
  searches_ = 0;
  dead_goals_.clear();
  viewed_.assign(view.occupancy_map() != nullptr ? view.occupancy_map()->spec().size() : 0, 0);
  goto_.reset();
  target_.reset();
  since_look_ = 0;
  last_look_phi_ = 0.0;
  last_turn_ = 0;
  approach_escapes_ = 0;
  walked_straight_ = false;
  bumped_at_.reset();
  escape_bumps_ = BumpMemory::for_steps(view.config().steps);
  escape_turn_ = 0;
  if (options_.localize && view.occupancy_map() != nullptr) {
    // The first fan (taken at the known start) anchors the field; every later one is matched.
    matcher_.reset(view.occupancy_map()->spec());
    matcher_.add(view.estimated_pose(), view.depth_scan());
    view.set_localizer(
        [this](const Pose2& estimate, const DepthScan& scan) { return matcher_.correct(estimate, scan); });
  }
  // Active Neural SLAM starts with a look around on the spot.
  spin_left_ = options_.look_around_turns;
  mode_ = NavMode::kLookAround;
}

void VslamNavigator::mark_viewed(RobotView& view) {
  const CameraImage& img = view.last_image();
  if (viewed_.empty() || img.width <= 0) return;
  const MapView map = robot_map_view(view);
  const GridSpec& s = map.spec;
  const Pose2& p = view.estimated_pose();
  const double f = 0.5 * img.width / std::tan(0.5 * view.config().camera.hfov);
  const int row = img.height / 2;  // the horizontal row: its range is how far the view reaches
  const double step = 0.5 * s.cell;
  for (int k = 0; k < options_.view_rays; ++k) {
    const int u = (2 * k + 1) * img.width / (2 * options_.view_rays);
    const double bearing = std::atan((0.5 * img.width - (u + 0.5)) / f);
    const double r =
        std::min<double>(options_.view_range, img.range[static_cast<std::size_t>(row * img.width + u)]);
    const Vec2 d(std::cos(p.phi + bearing), std::sin(p.phi + bearing));
    for (double t = 0.0; t <= r; t += step) {
      const GridIndex g = s.cell_of(p.position() + t * d);
      if (!s.contains(g)) break;
      viewed_[s.linear(g)] = 1;
    }
  }
}

double VslamNavigator::unseen_in_view(RobotView& view) const {
  if (viewed_.empty()) return 0.0;
  const MapView map = robot_map_view(view);
  const GridSpec& s = map.spec;
  const Pose2& p = view.estimated_pose();
  const double hfov = view.config().camera.hfov;
  const double step = 0.5 * s.cell;
  int unseen = 0;
  std::size_t last = static_cast<std::size_t>(-1);
  for (int k = 0; k < options_.view_rays; ++k) {
    const double bearing = 0.5 * hfov - (k + 0.5) * hfov / options_.view_rays;
    const Vec2 d(std::cos(p.phi + bearing), std::sin(p.phi + bearing));
    for (double t = 0.0; t <= options_.view_range; t += step) {
      const GridIndex g = s.cell_of(p.position() + t * d);
      if (!s.contains(g)) break;
      const std::size_t i = s.linear(g);
      if (map.is_explored(i) && map.obstacle[i] > 0.5f) break;
      if (i != last && viewed_[i] == 0) ++unseen;  // cells crossed by several rays count more:
      last = i;                                    // a wide view of new ground is worth a frame
    }
  }
  return unseen * s.cell * s.cell * (0.5 * s.cell / step);
}

void VslamNavigator::sighting(RobotView& view) {
  last_look_phi_ = view.estimated_pose().phi;
  since_look_ = 0;
  const auto det = view.look();
  mark_viewed(view);
  if (det) {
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

Action VslamNavigator::escape(RobotView& view, std::optional<double> toward) {
  escaping_ = true;
  const double turn = view.config().steps.turn;
  if (toward && std::abs(*toward) > 0.5 * turn) return *toward > 0.0 ? Action::kLeft : Action::kRight;
  // Room ahead: the shortest beam within 12 deg of the heading; room to each side: the mean range.
  const DepthScan& scan = view.depth_scan();
  double ahead = scan.max_range, left = 0.0, right = 0.0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (std::abs(scan.angles[i]) <= deg2rad(12.0)) ahead = std::min(ahead, scan.ranges[i]);
    (scan.angles[i] > 0.0 ? left : right) += scan.ranges[i];
  }
  // A forward that bumped is not tried again from the same spot within 30 deg of its heading
  // (BumpMemory): alternating one turn and that forward bumped hundreds of times.
  const Pose2& p = view.estimated_pose();
  if (view.collided() && view.last_action() == static_cast<int>(Action::kForward)) escape_bumps_.add(p);
  escape_bumps_.forget_far_from(p);
  const bool bumped_here = escape_bumps_.blocks(p);
  if (ahead >= options_.escape_room && !bumped_here) {
    escape_turn_ = 0;
    return Action::kForward;
  }
  // Keep turning the way the escape began: the side sums change as the robot turns, and
  // re-choosing every step rocks it on the spot.
  if (escape_turn_ == 0) escape_turn_ = left >= right ? 1 : -1;
  return escape_turn_ > 0 ? Action::kLeft : Action::kRight;
}

std::optional<Action> VslamNavigator::approach(RobotView& view) {
  const Pose2& p = view.estimated_pose();
  // A failed forward of the straight walk goes into the planner's overlay (the walker reports
  // its own). The straight walk then hands over to the planner until the robot has moved: the
  // bumped cell can lie just off the sampled line (a corner the line clips), and the same forward
  // from the same pose would bump again, hundreds of times.
  if (view.collided() && walked_straight_) {
    goto_.planner().report_collision(p);
    bumped_at_ = p.position();
  }
  walked_straight_ = false;
  if (bumped_at_ && (p.position() - *bumped_at_).norm() > 0.5 * view.config().steps.forward) bumped_at_.reset();
  // At the estimate without success: it was wrong (the caller looks again).
  if ((*target_ - p.position()).norm() <= goto_.planner().options().goal_tolerance) return std::nullopt;
  const double err = angle_diff(std::atan2(target_->y() - p.y, target_->x() - p.x), p.phi);
  // Straight at it while the map holds nothing on the line: the camera saw the target, so the
  // line is free at camera height, and the planner's cell path would only add turns.
  if (!bumped_at_ && line_clear(view, p.position(), *target_)) {
    approach_escapes_ = 0;
    walked_straight_ = true;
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
  if (auto a = goto_.next(view)) {
    approach_escapes_ = 0;
    return a;
  }
  // The planner sees no way (the robot's own cell marked, say): edge toward the target on the
  // depth fan for a while before giving the estimate up.
  if (++approach_escapes_ > options_.approach_escapes) return std::nullopt;
  goto_.set_goal(*target_);
  return escape(view, err);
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
  const auto goal = choose_global_goal(clusters, view.estimated_pose(), map, options_.global,
                                       viewed_.empty() ? nullptr : &viewed_);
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
  // No goal the planner can walk to (its own cell marked, phantom walls around): move on the
  // depth fan until the map lets it plan again.
  return escape(view, std::nullopt);
}

NavCommand VslamNavigator::act(RobotView& view) {
  const Pose2& p = view.estimated_pose();
  // A new escape chooses its turn direction afresh.
  if (!escaping_) escape_turn_ = 0;
  escaping_ = false;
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
  if (target_) {
    if (since_look_ >= period) sighting(view);
  } else if (since_look_ >= options_.look_every ||
             (since_look_ >= options_.look_min_gap && unseen_in_view(view) >= options_.look_unseen)) {
    // Exploring: a frame when the camera would show ground no frame has shown.
    sighting(view);
  }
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
  escaping_ = false;
  const Action a = explore(view);
  mode_ = escaping_ ? NavMode::kEscape : NavMode::kExplore;
  return NavCommand::primitive(a);
}

}  // namespace wdt
