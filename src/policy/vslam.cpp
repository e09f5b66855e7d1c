#include "wdt/policy/vslam.hpp"

#include <cmath>

namespace wdt {

namespace {
int explored_cells(const RobotView& view) {
  const MapView map = robot_map_view(view);
  int n = 0;
  for (std::size_t i = 0; i < map.spec.size(); ++i) n += map.is_explored(i) ? 1 : 0;
  return n;
}
}  // namespace

void VslamNavigator::reset(const TaskContext& context, RobotView& view) {
  rng_ = Rng(derive_seed({"vslam-explore", static_cast<std::int64_t>(context.seed)}));
  walker_.reset();
  target_.reset();
  goal_.reset();
  goal_age_ = 0;
  frames_ = 0;
  since_look_ = 0;
  final_steps_ = 0;
  look_arounds_.clear();
  explored_ = explored_at_look_ = explored_cells(view);
  // Active Neural SLAM starts with a look around on the spot.
  start_look_around(view);
}

void VslamNavigator::start_look_around(RobotView& view) {
  spin_left_ = options_.look_around_turns;
  look_arounds_.push_back(view.estimated_pose().position());
  sighting(view);
}

void VslamNavigator::sighting(RobotView& view) {
  ++frames_;
  last_look_phi_ = view.estimated_pose().phi;
  since_look_ = 0;
  explored_at_look_ = explored_;
  if (const auto det = view.look()) {
    const Pose2& p = view.estimated_pose();
    const double h = p.phi + det->bearing;
    // The latest sighting replaces the estimate: it is the closest (the range error grows with it).
    target_ = Vec2(p.x + det->range * std::cos(h), p.y + det->range * std::sin(h));
    if (final_steps_ == 0) walker_.set_goal(*target_);
    spin_left_ = 0;
  }
}

Action VslamNavigator::explore(RobotView& view) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (!goal_ || !walker_.has_goal() || goal_age_ >= options_.global_period) {
      const MapView map = robot_map_view(view);
      const auto goal = choose_global_goal(frontiers(map), view.estimated_pose(), map, options_.global);
      if (goal) {
        goal_ = goal->target;
      } else {
        // Nothing reachable to explore: a random 2 m excursion shakes the map loose.
        const double h = rng_.uniform(-kPi, kPi);
        const Pose2& p = view.estimated_pose();
        goal_ = Vec2(p.x + 2.0 * std::cos(h), p.y + 2.0 * std::sin(h));
      }
      walker_.set_goal(*goal_);
      goal_age_ = 0;
    }
    ++goal_age_;
    if (auto a = walker_.next(view)) return *a;
    goal_.reset();  // reached or unreachable: choose again
  }
  return rng_.uniform() < 0.5 ? Action::kLeft : Action::kRight;
}

NavCommand VslamNavigator::act(RobotView& view) {
  const int explored_now = explored_cells(view);
  const double cell_area = view.occupancy_map()->spec().cell * view.occupancy_map()->spec().cell;
  const double opened = (explored_now - explored_) * cell_area;
  explored_ = explored_now;
  const Pose2& p = view.estimated_pose();
  ++since_look_;
  if (!target_ && spin_left_ == 0) {
    // Explore. A room opening up (a burst of new map) earns a look-around unless one was made
    // near; otherwise look when the camera may see something new: new map, a turn, a timeout.
    bool near = false;
    for (const Vec2& q : look_arounds_) near = near || (q - p.position()).norm() < options_.look_around_spacing;
    if (opened >= options_.room_open_area && !near) {
      start_look_around(view);
    } else if ((explored_ - explored_at_look_) * cell_area >= options_.look_new_area ||
               std::abs(angle_diff(p.phi, last_look_phi_)) >= options_.look_turn ||
               since_look_ >= options_.look_timeout) {
      sighting(view);
    }
    if (!target_ && spin_left_ == 0) {
      mode_ = NavMode::kExplore;
      return NavCommand::primitive(explore(view));
    }
  }
  if (!target_) {
    // Looking around on the spot: a frame every look_around_every turns.
    mode_ = NavMode::kLookAround;
    const int done = options_.look_around_turns - spin_left_;
    if (done > 0 && done % options_.look_around_every == 0 && since_look_ > 0) sighting(view);
    if (!target_) {
      --spin_left_;
      return NavCommand::primitive(Action::kLeft);
    }
  }
  // Approach: re-look often near the estimate, where its error matters and the view changes fast.
  mode_ = NavMode::kApproach;
  const double to_target = (*target_ - p.position()).norm();
  if (since_look_ >= (to_target < 1.5 ? 2 : options_.look_every_approach)) sighting(view);
  if (!walker_.has_goal() && final_steps_ == 0) walker_.set_goal(*target_);
  if (final_steps_ == 0) {
    if (auto a = walker_.next(view)) return NavCommand::primitive(*a);
    final_steps_ = 1;  // the planner is done (estimate reached or no map path): go straight at it
  }
  if (final_steps_ <= options_.final_approach_steps && to_target < 1.0) {
    ++final_steps_;
    const double err = angle_diff(std::atan2(target_->y() - p.y, target_->x() - p.x), p.phi);
    if (std::abs(err) > 0.5 * view.config().steps.turn)
      return NavCommand::primitive(err > 0 ? Action::kLeft : Action::kRight);
    if (!view.collided()) return NavCommand::primitive(Action::kForward);
  }
  // Still no success at the estimate: forget it and look around from here.
  final_steps_ = 0;
  target_.reset();
  goal_.reset();
  walker_.clear();
  start_look_around(view);
  mode_ = NavMode::kLookAround;
  --spin_left_;
  return NavCommand::primitive(Action::kLeft);
}

}  // namespace wdt
