#include "wdt/policy/wan.hpp"

#include <algorithm>
#include <cmath>

#include "wdt/core/error.hpp"
#include "wdt/policy/learned.hpp"

namespace wdt {

LinkStateClassifier load_link_state_classifier(const std::filesystem::path& file) {
  LinkStateClassifier c;
  c.model = load_model(file);
  const std::string src = file.string();
  // The observation's first three groups (wireless, mask, total SNR), in their order.
  const std::vector<int> slots =
      bind_input_groups(*c.model, std::span(kObsGroups).first<kClassifierGroups>(), src);
  std::copy(slots.begin(), slots.end(), c.input_slot.begin());
  c.logits_output = c.model->output_index("logits");
  if (c.logits_output < 0 || c.model->outputs()[static_cast<std::size_t>(c.logits_output)].size != 3)
    throw Error(src, "outputs", "needs an output 'logits' of 3 classes");
  return c;
}

namespace {
// 1-NLOS subgoals along the AoA are not snapped aside: the AoA then points at a wall (a reflection)
// and one exploration step serves better than a detour to a nearby free cell.
LocalPlannerOptions subgoal_planner_options() {
  LocalPlannerOptions o = navigator_planner_options();
  o.goal_snap_radius = 0.0;
  return o;
}
}  // namespace

// True when no map cell (0.25 m) that the segment from `from` along `heading` for `distance`
// crosses is a seen obstacle (explored, obstacle probability > 0.5): the next forward move is free
// as far as the robot has seen. (Inflating by the robot radius would close every doorway at this
// cell size; the world's collisions and the planner's detour handle the rest.)
bool segment_free(const MapView& map, const Vec2& from, double heading, double distance) {
  const GridSpec& s = map.spec;
  const Vec2 dir(std::cos(heading), std::sin(heading));
  const int samples = static_cast<int>(std::ceil(distance / (0.25 * s.cell)));
  for (int k = 1; k <= samples; ++k) {
    const GridIndex c = s.cell_of(from + (distance * k / samples) * dir);
    if (!s.contains(c)) continue;
    const std::size_t i = s.linear(c);
    if (map.is_explored(i) && map.obstacle[i] > 0.5f) return false;
  }
  return true;
}

WanNavigator::WanNavigator(std::shared_ptr<const LinkStateClassifier> classifier, WanOptions options)
    : classifier_(std::move(classifier)),
      options_(options),
      evaluator_(classifier_->model, 1),
      state_(*classifier_->model, 1),
      subgoal_walker_(subgoal_planner_options()) {
  for (const NnOutput& o : classifier_->model->outputs()) outputs_.emplace_back(static_cast<std::size_t>(o.size));
  for (auto& o : outputs_) output_ptrs_.push_back(o.data());
}

int WanNavigator::classify(const WirelessObservation& w) {
  // The model runs on every observation, outage included: a recurrent classifier's state is the
  // history of all of them, as the trainer fed it (wdt_train/classifier.py).
  const std::array<const float*, kClassifierGroups> groups = {w.features.data(), w.mask.data(), &w.total_snr_db};
  std::array<const float*, kClassifierGroups> inputs{};
  for (std::size_t i = 0; i < groups.size(); ++i) inputs[static_cast<std::size_t>(classifier_->input_slot[i])] = groups[i];
  evaluator_.step(inputs, state_, output_ptrs_);
  if (w.outage) return 2;
  const auto& logits = outputs_[static_cast<std::size_t>(classifier_->logits_output)];
  return static_cast<int>(std::max_element(logits.begin(), logits.end()) - logits.begin());
}

std::span<const float> WanNavigator::last_logits() const {
  return outputs_[static_cast<std::size_t>(classifier_->logits_output)];
}

void WanNavigator::reset(const TaskContext& context, RobotView& /*view*/) {
  aoa_walker_.reset();
  subgoal_walker_.reset();
  explorer_.reset(derive_seed({"wan-explore", static_cast<std::int64_t>(context.seed)}));
  visits_.clear();
  bumped_cells_.clear();
  escape_left_ = 0;
  last_turn_ = 0;
  los_streak_ = 0;
  following_ = false;
  have_mode_ = false;
  streak_ = 0;
  have_cell_ = false;
  mode_ = NavMode::kExplore;
  state_.reset();
}

std::optional<Action> WanNavigator::follow_subgoals(RobotView& view) {
  const Pose2& p = view.estimated_pose();
  const WirelessObservation& w = view.wireless();
  for (int attempt = 0; attempt < 2; ++attempt) {
    // Re-aim only once the subgoal is reached (or blocked, or walked on too long): re-aiming on
    // every measurement turns the robot back and forth on AoA noise.
    if (!subgoal_walker_.has_goal() || subgoal_walker_.steps_on_goal() >= options_.max_steps_per_subgoal) {
      // Within one turn step of straight ahead, keep the heading.
      const double aoa = static_cast<double>(w.features[obs::kAoa]);  // the strongest path's
      const double h = p.phi + (std::abs(aoa) <= view.config().steps.turn ? 0.0 : aoa);
      subgoal_walker_.set_goal(
          Vec2(p.x + options_.subgoal_distance * std::cos(h), p.y + options_.subgoal_distance * std::sin(h)));
    }
    if (auto a = subgoal_walker_.next(view)) return a;
  }
  return std::nullopt;  // the AoA points into something the map calls blocked
}

std::optional<Action> WanNavigator::follow_aoa(RobotView& view) {
  const Pose2& p = view.estimated_pose();
  const WirelessObservation& w = view.wireless();
  const ActionSteps& steps = view.config().steps;
  // A detour the local planner is walking (the way along the AoA was blocked) runs to its end.
  if (aoa_walker_.has_goal() && aoa_walker_.steps_on_goal() < options_.max_steps_per_subgoal) {
    if (auto a = aoa_walker_.next(view)) return a;
  }
  aoa_walker_.clear();
  const MapView map = robot_map_view(view);
  const double look = steps.forward + options_.clearance;
  // Along the strongest path's AoA ([5]). It is measured relative to the true heading; the
  // estimated heading + AoA is the odometry-frame direction the robot believes it.
  const double bearing = p.phi + static_cast<double>(w.features[obs::kAoa]);
  const double err = angle_diff(bearing, p.phi);
  // Turn while the bearing is more than 3/4 of a turn step off; reversing the last turn needs a
  // full step (AoA noise must not rock the robot left-right).
  const bool reverse = last_turn_ != 0 && (err > 0) != (last_turn_ > 0);
  if (std::abs(err) > (reverse ? 1.0 : 0.75) * steps.turn) {
    last_turn_ = err > 0 ? 1 : -1;
    return err > 0 ? Action::kLeft : Action::kRight;
  }
  last_turn_ = 0;
  const bool bumped = view.collided() && view.last_action() == static_cast<int>(Action::kForward);
  const Vec2 ahead = p.position() + look * Vec2(std::cos(bearing), std::sin(bearing));
  const GridIndex ahead_cell = map.spec.cell_of(ahead);
  // A bump marks the cell ahead: what the depth fan does not show (glazing, low furniture) stays
  // blocked for the straight walk, else the robot walks into it again after every detour.
  if (bumped) bumped_cells_.insert({ahead_cell.ix, ahead_cell.iy});
  if (!bumped && !bumped_cells_.contains({ahead_cell.ix, ahead_cell.iy}) &&
      segment_free(map, p.position(), bearing, look))
    return Action::kForward;
  // Blocked straight ahead (a collision, or the map): the local planner finds the way round to a
  // point along the bearing (snapped to a free cell near it).
  // Blocked straight ahead (a collision, the map, or a cell bumped into before): the local planner
  // finds the way round to a point along the bearing (snapped to a free cell near it).
  aoa_walker_.set_goal(p.position() + options_.subgoal_distance * Vec2(std::cos(bearing), std::sin(bearing)));
  if (auto a = aoa_walker_.next(view)) return a;
  return std::nullopt;
}

NavCommand WanNavigator::act(RobotView& view) {
  const Pose2& p = view.estimated_pose();
  const WirelessObservation& w = view.wireless();
  const int link_state = classify(w);  // every step, escape included: the classifier's history
  // Loop escape ([5]): a cell entered too often means the AoA keeps leading back here. Entries, not
  // steps, are counted: turning on the spot is no loop.
  const std::pair<int, int> cell{static_cast<int>(std::floor(p.x / 0.25)), static_cast<int>(std::floor(p.y / 0.25))};
  if (!have_cell_ || cell != last_cell_) {
    have_cell_ = true;
    last_cell_ = cell;
    if (++visits_[cell] > options_.loop_visits && escape_left_ == 0) {
      escape_left_ = options_.escape_steps;
      visits_[cell] = 0;
      aoa_walker_.clear();
      subgoal_walker_.clear();
    }
  }
  if (escape_left_ > 0) {
    --escape_left_;
    mode_ = NavMode::kEscape;
    return NavCommand::primitive(explorer_.next(view));
  }
  const bool follow_now = link_state <= 1 && w.mask[0] > 0;
  // Mode hysteresis: the classifier is right ~78% of the time, so one contrary prediction must not
  // flip between AoA following and exploration (each flip throws away the current subgoal).
  if (!have_mode_ || follow_now == following_) {
    following_ = follow_now;  // the first prediction sets the mode
    have_mode_ = true;
    streak_ = 0;
  } else if (++streak_ >= options_.switch_after) {
    following_ = follow_now;
    streak_ = 0;
    aoa_walker_.clear();
    subgoal_walker_.clear();
  }
  if (following_ && w.mask[0] > 0) {
    // Predicted LOS: the AoA is the target's direction, walked straight (turns, then forward moves)
    // with a planner detour where something blocks it. Predicted 1-NLOS: the strongest path arrives
    // off a reflector, so subgoals along it, re-aimed at each one, turn the robot round the corner.
    los_streak_ = link_state == 0 ? los_streak_ + 1 : 0;
    const bool straight = options_.straight_los && los_streak_ >= options_.straight_after;
    if (auto a = straight ? follow_aoa(view) : follow_subgoals(view)) {
      mode_ = NavMode::kFollowAoa;
      return NavCommand::primitive(*a);
    }
    // Every path's AoA points into something the map calls blocked: explore this step instead.
  }
  mode_ = NavMode::kExplore;
  return NavCommand::primitive(explorer_.next(view));
}

}  // namespace wdt
