#include "wdt/policy/wan.hpp"

#include <algorithm>
#include <Eigen/Dense>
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
double deg(double d) { return d * kPi / 180.0; }

// The planner walkers of the approach: the farthest path point in line of sight within
// walker_lookahead, a heading error left alone while the line still passes within
// walker_miss of it (each correction is a whole turn; V-SLAM's walkers, docs/planning.md).
LocalPlannerOptions walker_options(const WanOptions& o, double unknown_cost) {
  LocalPlannerOptions p = navigator_planner_options();
  p.lookahead = o.walker_lookahead;
  p.miss_tolerance = o.walker_miss;
  p.unknown_cost = unknown_cost;
  return p;
}

LocalPlannerOptions lax_walker_options(const WanOptions& o, double unknown_cost) {
  LocalPlannerOptions p = walker_options(o, unknown_cost);
  if (o.lax_obstacle_threshold > 0.0) p.obstacle_threshold = o.lax_obstacle_threshold;
  if (o.lax_inflation_radius >= 0.0) p.inflation_radius = o.lax_inflation_radius;
  return p;
}

// Length of the line from `from` along `heading` (at most max) before its first cell the map has
// not explored (or off the map).
double explored_line_length(const MapView& map, const Vec2& from, double heading, double max) {
  const GridSpec& s = map.spec;
  const Vec2 dir(std::cos(heading), std::sin(heading));
  const double step = 0.25 * s.cell;  // a quarter cell: the line cannot hop over a cell
  for (double t = step; t <= max + 1e-9; t += step) {
    const GridIndex c = s.cell_of(from + t * dir);
    if (!s.contains(c) || !map.is_explored(s.linear(c))) return t - step;
  }
  return max;
}
}  // namespace

WanNavigator::WanNavigator(std::shared_ptr<const LinkStateClassifier> classifier, WanOptions options)
    : classifier_(std::move(classifier)),
      options_(options),
      evaluator_(classifier_->model, 1),
      state_(*classifier_->model, 1),
      detour_(walker_options(options, 2.0)),
      route_(walker_options(options, options.route_unknown_cost)),
      lax_detour_(lax_walker_options(options, 2.0)),
      explorer_(options.explore),
      matcher_(options.matcher) {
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

void WanNavigator::reset(const TaskContext& context, RobotView& view) {
  detour_.reset();
  lax_detour_.reset();
  lax_detours_ = 0;
  route_.reset();
  explorer_.reset(derive_seed({"wan-explore", static_cast<std::int64_t>(context.seed)}));
  visits_.clear();
  bumped_cells_.clear();
  dead_ends_.clear();
  followed_aod_.reset();
  steer_dev_ = 0.0;
  approach_until_ = 0;
  target_samples_ = 0;
  bearings_.clear();
  best_distance_ = 0.0;
  best_step_ = 0;
  route_left_ = 0;
  approach_pause_until_ = 0;
  follow_pause_until_ = 0;
  last_confirm_step_ = 0;
  routes_ = 0;
  heading_error_ = 0.0;  // the odometry starts at the known start pose
  heading_error_var_ = 0.0;
  straight_bearing_ = 0.0;
  escape_left_ = 0;
  escapes_ = 0;
  guarded_forwards_ = 0;
  replans_ = 0;
  last_turn_ = 0;
  following_ = false;
  have_mode_ = false;
  link_state_ = 0;
  streak_ = 0;
  have_cell_ = false;
  mode_ = NavMode::kExplore;
  state_.reset();
  if (options_.localize && view.occupancy_map() != nullptr) {
    // The first fan (taken at the known start) anchors the field; every later one is matched.
    matcher_.reset(view.occupancy_map()->spec());
    matcher_.add(view.estimated_pose(), view.depth_scan());
    view.set_localizer([this](const Pose2& estimate, const DepthScan& scan) {
      const Pose2 corrected = matcher_.correct(estimate, scan);
      // The tracked heading error is estimated minus true heading: it moves with the estimate.
      heading_error_ = wrap_angle(heading_error_ + angle_diff(corrected.phi, estimate.phi));
      return corrected;
    });
  }
}

bool WanNavigator::walkable(const MapView& map, const Pose2& pose, double aoa, double distance) const {
  // The AoA is relative to the true heading; the estimated heading + AoA is the direction in the
  // odometry frame the map is built in.
  return free_line_length(map, bumped_cells_, pose.position(), pose.phi + aoa, distance) >= distance - 1e-9;
}

void WanNavigator::clear_detours() {
  detour_.clear();
  lax_detour_.clear();
}

bool WanNavigator::lane_walkable(const MapView& map, const Pose2& pose, double aoa, double distance) const {
  // The line and its two parallels at early_half_width (the robot's radius): a bare line grazing
  // a box's corner lets the robot bump it.
  const Vec2 side(-std::sin(pose.phi + aoa), std::cos(pose.phi + aoa));
  const double h = options_.early_half_width;
  for (const double lateral : {0.0, -h, h})
    if (free_line_length(map, bumped_cells_, pose.position() + lateral * side, pose.phi + aoa, distance) <
        distance - 1e-9)
      return false;
  return true;
}

int WanNavigator::choose_path(RobotView& view, const MapView& map) {
  const Pose2& p = view.estimated_pose();
  const WirelessObservation& w = view.wireless();
  const double look = view.config().steps.forward + options_.clearance;
  const auto aoa = [&](int i) {
    return static_cast<double>(w.features[static_cast<std::size_t>(obs::kAoa + i)]);
  };
  const auto aod = [&](int i) {
    return static_cast<double>(w.features[static_cast<std::size_t>(obs::kAod + i)]);
  };
  const auto snr = [&](int i) { return w.features[static_cast<std::size_t>(obs::kSnr + i)]; };
  const double same = deg(options_.same_path_deg);
  const auto dead = [&](int i) {
    for (const auto& [d, until] : dead_ends_)
      if (std::abs(angle_diff(aod(i), d)) < same) return true;
    return false;
  };
  const auto acquirable = [&](int i) {
    return w.mask[static_cast<std::size_t>(i)] > 0 && !dead(i) &&
           walkable(map, p, aoa(i), options_.acquire_free);
  };
  // The path followed so far: the one whose AoD (a world direction at the Tx, steady while the
  // robot walks) is nearest to it. Paths change rank on 1 dB of SNR noise; following the AoA of
  // whichever is strongest would swing the robot between them.
  int followed = -1;
  if (followed_aod_) {
    double best = same;
    for (int i = 0; i < kMaxPaths; ++i) {
      if (w.mask[static_cast<std::size_t>(i)] <= 0) continue;
      const double d = std::abs(angle_diff(aod(i), *followed_aod_));
      if (d < best) {
        best = d;
        followed = i;
      }
    }
  }
  if (followed >= 0 && walkable(map, p, aoa(followed), look)) {
    const bool stronger =
        followed != 0 && snr(0) > snr(followed) + static_cast<float>(options_.prefer_strongest_db);
    if (!(stronger && acquirable(0))) return followed;
  }
  for (int i = 0; i < kMaxPaths; ++i)
    if (acquirable(i)) return i;
  return -1;
}

std::optional<double> WanNavigator::steer(const MapView& map, const Pose2& pose, double aoa, double max_dev,
                                          double look, double reach) {
  // The deviation kept so far needs only the next move free; a new one the longer acquire line,
  // so that the robot does not swing back to the AoA the moment one step along it is free.
  const double step = deg(10.0);
  const int n = static_cast<int>(std::round(max_dev / step));
  // Of +-m steps, first the side steered to before, else the one nearer the current heading.
  const double first_side = steer_dev_ != 0.0 ? (steer_dev_ > 0 ? 1.0 : -1.0) : (aoa > 0 ? -1.0 : 1.0);
  // Early: the smallest deviation (up to early_max_dev_deg) whose robot-wide lane is free for
  // `reach`, while what blocks the line is still far off and a small deviation passes it. Found
  // only at the next move, it took a steep deviation or the planner's detour, 10 to 30 turns.
  const int n_early = std::min(n, static_cast<int>(std::round(deg(options_.early_max_dev_deg) / step)));
  if (reach > look)
    for (int m = 0; m <= n_early; ++m)
      for (const double sign : {first_side, -first_side}) {
        const double dev = sign * m * step;
        if (lane_walkable(map, pose, aoa + dev, reach)) {
          steer_dev_ = dev;
          return aoa + dev;
        }
        if (m == 0) break;
      }
  for (int m = 0; m <= n; ++m) {
    for (const double sign : {first_side, -first_side}) {
      const double dev = sign * m * step;
      const bool kept = std::abs(dev - steer_dev_) < 0.5 * step;
      if (walkable(map, pose, aoa + dev, kept ? look : options_.acquire_free)) {
        steer_dev_ = dev;
        return aoa + dev;
      }
      if (m == 0) break;
    }
  }
  return std::nullopt;
}

std::optional<Action> WanNavigator::walk_heading(RobotView& view, const MapView& map, double aoa,
                                                 double max_dev, double keep, double reach) {
  const Pose2& p = view.estimated_pose();
  const ActionSteps& steps = view.config().steps;
  const double look = steps.forward + options_.clearance;
  // Round what stands on the AoA line by the smallest deviation whose line is free, not by a
  // planner detour whose 0.25 m cells cost turns.
  const std::optional<double> heading = steer(map, p, aoa, max_dev, look, reach);
  if (!heading) return std::nullopt;
  // Turn while the heading is more than 3/4 of a turn step off; reversing the last turn needs a
  // full step (AoA noise must not rock the robot left-right).
  // A wider `keep` (the approach's line still passes near the target) applies to the heading
  // actually driven, so it needs that line free too.
  const bool reverse = last_turn_ != 0 && (*heading > 0) != (last_turn_ > 0);
  const double band = (reverse ? 1.0 : 0.75) * steps.turn;
  const bool kept = std::abs(*heading) <= std::max(band, keep) && walkable(map, p, 0.0, look);
  if (std::abs(*heading) > band && !kept) {
    last_turn_ = *heading > 0 ? 1 : -1;
    return *heading > 0 ? Action::kLeft : Action::kRight;
  }
  last_turn_ = 0;
  if (kept) return Action::kForward;
  // Within the band but the driven line is blocked (a bumped cell) while the steered one slips
  // past it: turn onto the steered heading. A forward would run into the bump again, and did, 34
  // times in a row at a door jamb.
  if (walkable(map, p, *heading, look)) {
    last_turn_ = *heading > 0 ? 1 : -1;
    return *heading > 0 ? Action::kLeft : Action::kRight;
  }
  steer_dev_ = 0.0;
  return std::nullopt;
}

std::optional<Action> WanNavigator::approach(RobotView& view) {
  const Pose2& p = view.estimated_pose();
  const MapView map = robot_map_view(view);
  const Vec2 to = approach_target_ - p.position();
  if (to.norm() < view.config().steps.forward) {  // the estimate was off: re-estimate
    route_left_ = 0;
    target_samples_ = 0;
    return std::nullopt;
  }
  const double rel = angle_diff(std::atan2(to.y(), to.x()), p.phi);  // the AoA when just estimated
  // No progress toward the estimate for a while: a wall stands between, and the straight walk
  // and the short detour hand the robot to each other in front of it. Walk the planner's route
  // to the estimate itself (round through what the map has not seen) without the straight walk.
  if (to.norm() < best_distance_ - options_.progress_distance) {
    best_distance_ = to.norm();
    best_step_ = view.steps();
  }
  if (route_left_ == 0 && view.steps() - best_step_ > options_.progress_steps) {
    route_left_ = options_.route_steps;
    ++routes_;
    ++replans_;
    clear_detours();
    route_.set_goal(approach_target_);
  }
  if (route_left_ > 0) {
    --route_left_;
    if (!route_.has_goal() || (route_.goal() - approach_target_).norm() > 0.5)
      route_.set_goal(approach_target_);
    if (route_left_ > 0)
      if (auto a = route_.next(view)) return a;
    // Reached, blocked or spent: watch the progress anew.
    route_left_ = 0;
    route_.clear();
    best_distance_ = to.norm();
    best_step_ = view.steps();
  }
  // A detour the planner walks keeps the robot until the line to the target itself is open and
  // seen: swapping between it and the steered walk whenever a short stretch opens turns the
  // robot back and forth in front of the wall. Unexplored cells count as free for the walks, and
  // round a box the detour has shown only one face of, the line through its unseen side looked
  // open: the straight walk turned back into the box (8 turns) and the detour away again.
  const double open_line = std::min(to.norm(), options_.direct_max_distance);
  const bool line_open = walkable(map, p, rel, open_line) &&
                         explored_line_length(map, p.position(), p.phi + rel, open_line) >= open_line - 1e-9;
  // A lax detour in progress has its goal (next() clears a walker's goal when it ends).
  GoalWalker& walker = lax_detour_.has_goal() ? lax_detour_ : detour_;
  if (walker.has_goal() && detour_steps_ < options_.max_detour_steps && !line_open) {
    ++detour_steps_;
    const Vec2 goal = detour_goal(p, map.spec);
    if ((walker.goal() - goal).norm() > 0.5) walker.set_goal(goal);
    if (auto a = walker.next(view)) return a;
  }
  clear_detours();
  // Any heading whose straight line passes within approach_miss of the estimate is kept.
  const double keep =
      to.norm() > options_.approach_miss ? std::asin(options_.approach_miss / to.norm()) : kPi;
  // Round furniture in sight early (predicted LOS only: through walls, the wall on the line is no
  // furniture, and passing it early led along it, away from the door).
  const double reach = link_state_ == 0 ? std::min(to.norm(), options_.early_reach) : 0.0;
  if (auto a =
          walk_heading(view, map, rel, deg(options_.direct_max_dev_deg), std::min(keep, 0.5 * kPi), reach))
    return a;
  // The line is blocked (furniture, or the wall the path crosses): the planner walks round to
  // where the target is, through what the map has not seen yet if need be.
  steer_dev_ = 0.0;
  detour_.set_goal(detour_goal(p, map.spec));
  detour_steps_ = 0;
  ++replans_;
  if (auto a = detour_.next(view)) return a;
  // No way on the map: a door seen once at a glancing angle may read as a wall, a narrow one as
  // two cells the inflation closes. Cells seen occupied only a hit or two pass, and only occupied
  // cells block (the guard in act() still never drives into an occupied one).
  if (options_.lax_obstacle_threshold <= 0.0) return std::nullopt;
  lax_detour_.set_goal(detour_goal(p, map.spec));
  if (auto a = lax_detour_.next(view)) {
    ++lax_detours_;
    return a;
  }
  return std::nullopt;
}

std::optional<Action> WanNavigator::follow_paths(RobotView& view) {
  const WirelessObservation& w = view.wireless();
  const MapView map = robot_map_view(view);
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int k = choose_path(view, map);
    if (k < 0) break;
    const double aoa = static_cast<double>(w.features[static_cast<std::size_t>(obs::kAoa + k)]);
    const double aod = static_cast<double>(w.features[static_cast<std::size_t>(obs::kAod + k)]);
    if (!followed_aod_ || std::abs(angle_diff(aod, *followed_aod_)) > deg(options_.same_path_deg))
      steer_dev_ = 0.0;
    followed_aod_ = aod;
    if (auto a = walk_heading(view, map, aoa, deg(options_.follow_max_dev_deg))) return a;
    // The followed path runs into a wall here: its reflection point. Exclude it for a while and
    // re-acquire another (near the reflection point the Tx is often in sight).
    dead_ends_.emplace_back(aod, view.steps() + options_.dead_end_steps);
    followed_aod_.reset();
  }
  return std::nullopt;  // no path's AoA can be walked from here
}

bool WanNavigator::confirm_straight(const Pose2& p, const WirelessObservation& w) {
  // A path that is no reflection (LOS, or through walls: a slab shifts a ray but keeps its
  // direction) arrives from where it left the Tx: true heading + AoA = AoD + pi. With the
  // estimated heading the residual is the odometry's heading error (a random walk of a couple of
  // degrees per action), which a one-state Kalman filter tracks from the confirmed measurements.
  // The strongest path is confirmed straight when its residual lies within 3 sigma of the tracked
  // error; a reflection arrives elsewhere (only a grazing one would pass).
  if (w.mask[0] <= 0) return false;
  const double z = angle_diff(p.phi + w.features[obs::kAoa], w.features[obs::kAod] + kPi);
  const double e = angle_diff(z, heading_error_);
  const double s = heading_error_var_ + std::pow(deg(options_.los_residual_deg), 2);
  if (e * e > 9.0 * s || std::abs(e) > deg(options_.los_check_deg)) return false;
  // The target's bearing in the map's frame is measured twice: the AoA with the estimated heading,
  // and the AoD's reverse turned by the tracked heading error (the error's variance on top of the
  // AoD's). Fused, the bearing's noise is 1 / sqrt 2 of the AoA's where the error is well known.
  const double var_angle = 0.5 * std::pow(deg(options_.los_residual_deg), 2);  // AoA, AoD each
  const double aoa_bearing = p.phi + w.features[obs::kAoa];
  straight_bearing_ = options_.fuse_aod_bearing
                          ? fuse_angles(aoa_bearing, var_angle, w.features[obs::kAod] + kPi + heading_error_,
                                        var_angle + heading_error_var_)
                          : aoa_bearing;
  const double k = heading_error_var_ / s;
  heading_error_ = wrap_angle(heading_error_ + k * e);
  heading_error_var_ *= 1.0 - k;
  return true;
}

void WanNavigator::fuse_target(const Vec2& from, const Vec2& measured, int step) {
  // The mean of the last target_window confirmations (in the odometry frame, where the target
  // stands still): one measurement's AoA and SNR noise swing the bearing by a few degrees, and
  // every swing past the turn band is a turn. A confirmation far off the mean (another path)
  // starts a new one.
  const double off = (approach_target_ - measured).norm();
  const double gate = options_.target_gate_base + options_.target_gate_share * (measured - from).norm();
  const double now = (measured - from).norm();
  // A new approach (none for route_steps actions, or an expired one that confirms elsewhere)
  // watches its progress from here. One that resumes on the same estimate keeps the clock: in
  // front of a wall the approach comes and goes (its pauses, the other modes' turns in between),
  // and restarting the watch each time kept it from ever firing.
  const bool stale = target_samples_ == 0 || step - last_confirm_step_ > options_.route_steps;
  const bool expired = step >= approach_until_ && route_left_ == 0;
  last_confirm_step_ = step;
  if (stale || (expired && off > gate)) {
    approach_target_ = measured;
    target_samples_ = 1;
    best_distance_ = now;
    best_step_ = step;
    route_left_ = 0;
    return;
  }
  if (off > gate) {  // within an approach: a new mean, the same clock
    approach_target_ = measured;
    target_samples_ = 1;
    best_distance_ = std::min(best_distance_, now);
    return;
  }
  target_samples_ = std::min(target_samples_ + 1, options_.target_window);
  approach_target_ += (measured - approach_target_) / static_cast<double>(target_samples_);
}

double fuse_angles(double a, double var_a, double b, double var_b) {
  return wrap_angle(a + var_a / (var_a + var_b) * angle_diff(b, a));
}

std::optional<Vec2> intersect_bearings(std::span<const std::pair<Vec2, double>> lines, double rotation,
                                       double min_spread) {
  // Minimise the squared perpendicular distances to the lines: sum (I - d d^T) (x - p) = 0. Its
  // smaller eigenvalue per line is the mean squared sine of the lines' angles about their mean
  // direction: sin^2 of their rms spread.
  const auto direction = [&](std::size_t i) {
    return Vec2(std::cos(lines[i].second + rotation), std::sin(lines[i].second + rotation));
  };
  const auto solve = [&](const std::vector<bool>& use) -> std::optional<Vec2> {
    Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    int n = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (!use[i]) continue;
      const Vec2 d = direction(i);
      const Eigen::Matrix2d m = Eigen::Matrix2d::Identity() - d * d.transpose();
      a += m;
      b += m * lines[i].first;
      ++n;
    }
    if (n < 2) return std::nullopt;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(a);
    if (eig.eigenvalues()(0) / n < std::pow(std::sin(min_spread), 2)) return std::nullopt;
    return Vec2(a.ldlt().solve(b));
  };
  std::vector<bool> use(lines.size(), true);
  const std::optional<Vec2> first = solve(use);
  if (!first) return std::nullopt;
  // Once more without the lines far off the first point or pointing away from it (a grazing
  // reflection that passed the straightness test, a line taken before the estimate drifted).
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Vec2 r = *first - lines[i].first;
    const Vec2 d = direction(i);
    const double along = r.dot(d);
    const double across = std::abs(r.x() * d.y() - r.y() * d.x());
    use[i] = along > 0.0 && across < 0.5 + 0.1 * along;
  }
  return solve(use);
}

Vec2 WanNavigator::detour_goal(const Pose2& p, const GridSpec& spec) const {
  // Not beyond detour_distance: behind a wall the planner then looks for the nearest way through
  // (a far goal through unexplored cells leads it round whole rooms).
  const Vec2 to = approach_target_ - p.position();
  const double d = to.norm();
  if (d <= options_.detour_distance) return approach_target_;
  Vec2 goal = p.position() + (options_.detour_distance / d) * to;
  if (!spec.contains(spec.cell_of(goal))) goal = approach_target_;
  return goal;
}

double WanNavigator::snr_distance(const WirelessObservation& w) const {
  return std::pow(10.0, (options_.los_snr_at_1m_db - w.features[obs::kSnr]) / 20.0);
}

Vec2 WanNavigator::direct_target(const Pose2& p, const WirelessObservation& w, const GridSpec& spec) const {
  // Free space loses 20 log10 d; walls crossed lose more, so the distance is an upper bound there.
  double d = std::min(options_.direct_max_distance, snr_distance(w));
  const double bearing = straight_bearing_;  // confirm_straight's
  const Vec2 dir(std::cos(bearing), std::sin(bearing));
  // Inside the map (the planner calls a goal off it blocked).
  while (d > 0.5 && !spec.contains(spec.cell_of(p.position() + d * dir))) d -= 0.25;
  return p.position() + d * dir;
}

Action WanNavigator::decide(RobotView& view) {
  const Pose2& p = view.estimated_pose();
  const WirelessObservation& w = view.wireless();
  const int link_state = classify(w);  // every step, escape included: the classifier's history
  link_state_ = link_state;
  // The odometry's heading error grows by the actuation and odometry noise of every action.
  const double drift = std::hypot(view.config().actuation.heading, view.config().odometry.heading);
  heading_error_var_ += drift * drift;
  explorer_.observe(p.position(), w);
  // A forward that bumped marks the cell ahead: what the depth fan does not show (glazing, low
  // furniture) stays blocked for the AoA walk, else the robot walks into it again.
  if (view.collided() && view.last_action() == static_cast<int>(Action::kForward)) {
    const MapView map = robot_map_view(view);
    // The first cell ahead other than the robot's own (a 0.25 m move can stay inside a 0.25 m
    // cell), and the cells beside it across the heading: what the fan misses is furniture wider
    // than a cell, and marking one cell per bump makes the robot bump along it 10 deg at a time.
    const GridIndex own = map.spec.cell_of(p.position());
    const Vec2 ahead(std::cos(p.phi), std::sin(p.phi)), side(-ahead.y(), ahead.x());
    for (double reach = 0.5 * map.spec.cell; reach <= 2.0 * map.spec.cell; reach += 0.25 * map.spec.cell) {
      const Vec2 at = p.position() + reach * ahead;
      if (map.spec.cell_of(at) == own) continue;
      for (const double lateral : {0.0, -map.spec.cell, map.spec.cell}) {
        const GridIndex c = map.spec.cell_of(at + lateral * side);
        if (c != own) bumped_cells_.insert({c.ix, c.iy});
      }
      break;
    }
  }
  // Loop escape ([5]): a cell entered too often means the AoA keeps leading back here. Entries, not
  // steps, are counted: turning on the spot is no loop.
  const std::pair<int, int> cell{static_cast<int>(std::floor(p.x / 0.25)), static_cast<int>(std::floor(p.y / 0.25))};
  if (!have_cell_ || cell != last_cell_) {
    have_cell_ = true;
    last_cell_ = cell;
    if (++visits_[cell] > options_.loop_visits && escape_left_ == 0) {
      escape_left_ = options_.escape_steps;
      ++escapes_;
      visits_[cell] = 0;
      clear_detours();
      followed_aod_.reset();
      explorer_.clear();
    }
  }
  if (escape_left_ > 0) {
    if (--escape_left_ == 0) explorer_.clear();  // back to guided goals
    mode_ = NavMode::kEscape;
    return explorer_.next(view, bumped_cells_, false);
  }
  // The strongest path arrives straight from the Tx (LOS, or through walls), whatever the
  // classifier says: the target lies along its AoA, walked to directly.
  std::erase_if(dead_ends_, [&](const auto& d) { return d.second < view.steps(); });
  if (confirm_straight(p, w)) {
    const MapView map = robot_map_view(view);
    Vec2 measured = direct_target(p, w, map.spec);
    // Stored as world directions (the AoD's reverse: no heading in it), turned into the map's
    // frame by the heading error of the moment when solved: the estimated heading drifts by
    // 10 deg within a window, and lines taken with each moment's heading missed each other.
    const double bearing = straight_bearing_;
    bearings_.emplace_back(p.position(), wrap_angle(static_cast<double>(w.features[obs::kAod]) + kPi));
    if (static_cast<int>(bearings_.size()) > options_.bearing_window) bearings_.erase(bearings_.begin());
    if (const std::optional<Vec2> fix =
            intersect_bearings(bearings_, heading_error_, deg(options_.bearing_spread_deg))) {
      // Ahead along this bearing, and no farther than the SNR's distance allows (its noise
      // ~16 %): else the lines met behind (the estimate drifted) and the SNR is kept.
      const Vec2 r = *fix - p.position();
      const double snr_d = snr_distance(w);
      const double along = r.x() * std::cos(bearing) + r.y() * std::sin(bearing);
      if (along > 0.0 && r.norm() < 1.3 * snr_d + 0.5 && map.spec.contains(map.spec.cell_of(*fix)))
        measured = *fix;
    }
    fuse_target(p.position(), measured, view.steps());
    approach_until_ = view.steps() + options_.approach_hold;
    const double aod = static_cast<double>(w.features[obs::kAod]);
    if (!followed_aod_ || std::abs(angle_diff(aod, *followed_aod_)) > deg(options_.same_path_deg))
      steer_dev_ = 0.0;
    followed_aod_ = aod;
  }
  // A confirmation holds for a few actions: an unconfirmed measurement in between (noise, a
  // misclassified step) must not hand the robot to a mode that turns it elsewhere.
  // A no-progress route holds the approach while the path that confirmed it is out of sight.
  if ((view.steps() < approach_until_ || route_left_ > 0) && view.steps() >= approach_pause_until_) {
    if (auto a = approach(view)) {
      if (mode_ == NavMode::kExplore) explorer_.clear();  // a new frontier choice when exploring again
      mode_ = NavMode::kApproach;
      return *a;
    }
    // Neither the straight walk nor the planner can go on: the next confirmation would hand the
    // robot straight back here, one step each way. The other modes get a while first.
    // (At the estimate without success it is only off: the next confirmation re-estimates.)
    const bool at_estimate = (approach_target_ - p.position()).norm() < view.config().steps.forward;
    approach_until_ = 0;
    route_left_ = 0;
    if (!at_estimate) approach_pause_until_ = view.steps() + options_.approach_pause;
  }
  if (mode_ == NavMode::kApproach) clear_detours();
  const bool follow_now = link_state <= 1 && w.mask[0] > 0;
  // Mode hysteresis: one contrary prediction must not flip between AoA following and exploration
  // (each flip throws the current goal away).
  if (!have_mode_ || follow_now == following_) {
    following_ = follow_now;  // the first prediction sets the mode
    have_mode_ = true;
    streak_ = 0;
  } else if (++streak_ >= options_.switch_after) {
    following_ = follow_now;
    streak_ = 0;
    explorer_.clear();
  }
  if (following_ && w.mask[0] > 0 && view.steps() >= follow_pause_until_) {
    if (auto a = follow_paths(view)) {
      if (mode_ == NavMode::kExplore) explorer_.clear();  // a new frontier choice when exploring again
      mode_ = NavMode::kFollowAoa;
      return *a;
    }
    // No path's AoA can be walked from here: explore instead, for a while (one step each way
    // turned the robot left and right on the spot).
    follow_pause_until_ = view.steps() + options_.approach_pause;
  }
  mode_ = NavMode::kExplore;
  return explorer_.next(view, bumped_cells_);
}

NavCommand WanNavigator::act(RobotView& view) {
  Action a = decide(view);
  if (a == Action::kForward) {
    // Never into what the robot's own map holds as occupied: the planner's 5 deg heading
    // tolerance can clip a wall cell's corner. Turn toward the more open side.
    const Pose2& p = view.estimated_pose();
    const MapView map = robot_map_view(view);
    const double forward = view.config().steps.forward;
    static const CellSet kNone;
    if (free_line_length(map, kNone, p.position(), p.phi, forward) < forward - 1e-9) {
      const double turn = view.config().steps.turn;
      const double left = free_line_length(map, kNone, p.position(), p.phi + 3.0 * turn, 1.0);
      const double right = free_line_length(map, kNone, p.position(), p.phi - 3.0 * turn, 1.0);
      a = left >= right ? Action::kLeft : Action::kRight;
      ++guarded_forwards_;
    }
  }
  return NavCommand::primitive(a);
}

}  // namespace wdt
