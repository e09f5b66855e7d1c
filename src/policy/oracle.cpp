#include "wdt/policy/oracle.hpp"

#include <cmath>
#include <limits>

#include "wdt/core/error.hpp"
#include "wdt/planning/fewest_actions.hpp"

namespace wdt {

namespace {
constexpr double kPathTolerance = 0.12;  ///< m, lateral miss allowed at an intermediate path point
constexpr double kGoalMargin = 0.15;     ///< m, kept inside the success radius when aiming at the target
}  // namespace

void OracleNavigator::reset(const TaskContext& /*context*/, RobotView& /*view*/) {
  const World& w = truth_.world();
  const FloorPlan& plan = *truth_.task().plan;
  std::vector<Action> actions;
  if (truth_.fewest_plan()) {
    actions = *truth_.fewest_plan();
  } else {
    const auto r = fewest_actions(plan.grid, w.true_pose(), truth_.task().target().position, w.config().steps);
    if (!r) throw Error(plan.spec.file.string(), "targets", "the oracle finds no path to the target");
    actions = r->actions;
  }
  follow(std::move(actions), w.true_pose(), w.config());
  next_ = 0;
  progress_ = 0;
  on_plan_ = true;
}

void OracleNavigator::follow(std::vector<Action> plan, const Pose2& from, const SimConfig& config) {
  plan_ = std::move(plan);
  poses_ = {from};
  path_ = {from.position()};
  for (Action a : plan_) {
    poses_.push_back(apply_action(poses_.back(), a, config.steps));
    if (a == Action::kForward) path_.push_back(poses_.back().position());
  }
}

NavCommand OracleNavigator::act(RobotView& /*view*/) {
  const World& w = truth_.world();
  const Pose2 p = w.true_pose();
  if (on_plan_ && next_ < plan_.size()) {
    const Pose2& want = poses_[next_];
    // Replay while noise keeps the robot close to the planned pose (exactly, without noise).
    const bool near = (want.position() - p.position()).norm() < 0.08 && std::abs(angle_diff(want.phi, p.phi)) < deg2rad(4.0);
    const bool safe = plan_[next_] != Action::kForward ||
                      truth_.task().plan->grid.segment_free(p.position(), apply_action(p, Action::kForward, w.config().steps).position());
    if (near && safe) return NavCommand::primitive(plan_[next_++]);
    on_plan_ = false;  // noise moved the robot off the exact plan: track it from here on
  }
  // Nearest path point at or after the last one (monotone progress).
  double best = std::numeric_limits<double>::infinity();
  std::size_t nearest = progress_;
  for (std::size_t i = progress_; i < path_.size() && i < progress_ + 16; ++i) {
    const double d = (path_[i] - p.position()).norm();
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  progress_ = nearest;
  const FloorGrid& grid = truth_.task().plan->grid;
  const Vec2 target = truth_.task().target().position;
  // Aim as far ahead as a straight, collision-free line reaches: the target itself if it can, else
  // the farthest path point (a far aim point makes a heading error cost little lateral miss).
  Vec2 aim = path_[std::min(path_.size() - 1, nearest + 2)];
  double tolerance = kPathTolerance;
  if (grid.segment_free(p.position(), target)) {
    aim = target;
    tolerance = std::max(0.0, w.config().success_radius - kGoalMargin);
  } else {
    for (std::size_t i = path_.size() - 1; i > nearest + 2; --i) {
      if (grid.segment_free(p.position(), path_[i])) {
        aim = path_[i];
        break;
      }
    }
  }
  const double dist = (aim - p.position()).norm();
  const double err = angle_diff(std::atan2(aim.y() - p.y, aim.x() - p.x), p.phi);
  const double half_turn = 0.5 * w.config().steps.turn;
  // A heading error costs nothing while going straight on still passes within `tolerance` of the
  // aim point: a correction is a whole action, taken only when the miss would exceed it.
  const bool straight_is_fine = std::abs(err) < 0.5 * kPi && dist * std::abs(std::sin(err)) <= tolerance;
  // Hysteresis: reversing the last turn needs a full turn step of error, or heading noise makes
  // the robot rock left-right around the +-5 deg band.
  const double left_band = w.last_action() == static_cast<int>(Action::kRight) ? w.config().steps.turn : half_turn;
  const double right_band = w.last_action() == static_cast<int>(Action::kLeft) ? w.config().steps.turn : half_turn;
  if (!straight_is_fine && err > left_band) return NavCommand::primitive(Action::kLeft);
  if (!straight_is_fine && err < -right_band) return NavCommand::primitive(Action::kRight);
  if (grid.segment_free(p.position(), apply_action(p, Action::kForward, w.config().steps).position())) {
    blocked_ = 0;
    return NavCommand::primitive(Action::kForward);
  }
  // The straight step would graze an obstacle. Re-plan from the true pose (rare), then follow the
  // new plan the same way.
  if (++blocked_ >= 2) {
    blocked_ = 0;
    // The task's geodesic guides a weighted search (the start's plan is the exact one): an exact
    // re-plan from a far, noisy pose floods every room the detour passes (up to 2 s each).
    FewestActionsOptions options;
    if (truth_.geometry()) options.distance_hint = &truth_.geometry()->geodesic;
    options.heuristic_weight = 1.5;  // near-optimal re-plans at ~1/14 of the CPU (docs/planning.md)
    if (const auto r = fewest_actions(grid, p, truth_.task().target().position, w.config().steps, options)) {
      follow(r->actions, p, w.config());
      next_ = 0;
      progress_ = 0;
      on_plan_ = true;
      if (!plan_.empty()) return NavCommand::primitive(plan_[next_++]);
    }
  }
  return NavCommand::primitive(err >= 0 ? Action::kLeft : Action::kRight);
}

}  // namespace wdt
