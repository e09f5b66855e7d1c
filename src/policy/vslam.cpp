#include "wdt/policy/vslam.hpp"

#include <cmath>

namespace wdt {

void VslamNavigator::reset(const TaskContext& context, RobotView& /*view*/) {
  explorer_.reset(derive_seed({"vslam-explore", static_cast<std::int64_t>(context.seed)}));
  goto_.reset();
  target_.reset();
  since_look_ = 0;
  last_look_phi_ = 0.0;
  // One full turn of 36 x 10 deg, looking every 30 deg, unless the target is seen first.
  spin_left_ = 36;
}

void VslamNavigator::sighting(RobotView& view) {
  last_look_phi_ = view.estimated_pose().phi;
  since_look_ = 0;
  if (const auto det = view.look()) {
    const Pose2& p = view.estimated_pose();
    const double h = p.phi + det->bearing;
    target_ = Vec2(p.x + det->range * std::cos(h), p.y + det->range * std::sin(h));
    goto_.set_goal(*target_);
  }
}

NavCommand VslamNavigator::act(RobotView& view) {
  // First a look around on the spot (as Active Neural SLAM starts), until the target is seen.
  if (spin_left_ > 0 && !target_) {
    --spin_left_;
    // Every third turn (30 deg apart) is enough for the camera's 79 deg field of view.
    if (spin_left_ % 3 != 2) return NavCommand::primitive(Action::kLeft);
    sighting(view);
    if (!target_) return NavCommand::primitive(Action::kLeft);
    spin_left_ = 0;
  }
  // Look when the view has changed: after turning 30 deg since the last frame, or after a few
  // steps (forward moves change the view little); often when close to the estimate (re-look).
  const Pose2& p = view.estimated_pose();
  int period = target_ ? options_.look_every_goto : options_.look_every;
  if (target_ && (*target_ - p.position()).norm() < 1.5) period = 2;
  ++since_look_;
  if (since_look_ >= period || std::abs(angle_diff(p.phi, last_look_phi_)) >= deg2rad(30.0)) sighting(view);
  if (target_) {
    if (!goto_.has_goal()) goto_.set_goal(*target_);
    if (auto a = goto_.next(view)) return NavCommand::primitive(*a);
    // Reached the estimate without success, or blocked: forget it and look around on the spot.
    target_.reset();
    spin_left_ = 36;
    return NavCommand::primitive(Action::kLeft);
  }
  return NavCommand::primitive(explorer_.next(view));
}

}  // namespace wdt
