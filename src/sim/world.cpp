#include "wdt/sim/world.hpp"

#include <cassert>
#include <cmath>
#include <limits>

#include "wdt/core/error.hpp"

namespace wdt {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// What the reward ingredients need from the state a step starts in.
struct Snapshot {
  Vec2 pos;
  double geo = 0.0;
  int link = 2;
  double aoa = kNaN;   ///< world AoA of the strongest path; NaN where the AoA mask is 0
  double nu = kNaN;    ///< snr_ascent; NaN where none
};

int link_at(const WirelessField& field, GridIndex g) {
  if (!field.has(g)) return 2;
  const Channel& ch = field.at(g);
  return ch.outage ? 2 : static_cast<int>(ch.link_state);
}
}  // namespace

World::World(const SimConfig& config) : config_(config), executor_(config) {
  config_.validate();
  if (config_.mapping) {
    map_ = std::make_unique<OccupancyMap>(config_.map);
    const auto m = static_cast<std::size_t>(config_.map.map_size);
    own_map_.assign(2 * m * m, 0.0f);
    map_out_ = own_map_.data();
    if (config_.localize) matcher_ = std::make_unique<ScanMatcher>();
  }
}

void World::set_map_buffer(float* buffer) {
  if (!map_) return;
  map_out_ = buffer != nullptr ? buffer : own_map_.data();
}

void World::reset(const Task& task, std::shared_ptr<const TaskGeometry> geometry) {
  task.validate();
  task_ = task;
  geometry_ = geometry ? std::move(geometry) : make_task_geometry(*task.plan, task.target_index);
  act_rng_ = Rng(task_.stream_seed("actuation"));
  odo_rng_ = Rng(task_.stream_seed("odometry"));
  wireless_rng_ = Rng(task_.stream_seed("wireless"));
  true_pose_ = est_pose_ = task_.start_pose();
  steps_ = decisions_ = 0;
  success_ = collided_ = false;
  last_action_ = -1;
  last_heading_ = 0.0;
  localizer_ = nullptr;
  executor_.reset();
  true_traj_.clear();
  est_traj_.clear();
  if (record_) {
    true_traj_.push_back(true_pose_);
    est_traj_.push_back(est_pose_);
  }
  if (map_) {
    // Map cells aligned with the floor grid's cells and centred on the floor plan (the robot
    // knows its start in the plan, so the odometry frame starts as the world frame).
    const GridSpec& gs = task_.plan->grid.spec();
    const int m = config_.map.map_size;
    const double d = config_.map.map_cell;
    Vec2 origin;
    if (std::abs(d - gs.cell) < 1e-9) {
      origin = gs.origin + d * Vec2((gs.width - m) / 2, (gs.height - m) / 2);
    } else {
      const Vec2 centre = gs.origin + 0.5 * gs.cell * Vec2(gs.width, gs.height);
      origin = centre - 0.5 * m * d * Vec2(1.0, 1.0);
    }
    map_->reset_origin(origin);
    std::fill(map_out_, map_out_ + 2 * static_cast<std::size_t>(m) * static_cast<std::size_t>(m), 0.0f);
    observe_map();
    if (matcher_) {
      // The first fan is taken at the known start: it anchors the matcher's field.
      anchor_pose_ = est_pose_;
      anchor_scan_ = scan_;
      anchor_pending_ = true;
      localizer_ = [this](const Pose2& estimate, const DepthScan& scan) {
        if (anchor_pending_) {
          matcher_->reset(map_->spec());
          matcher_->add(anchor_pose_, anchor_scan_);
          anchor_pending_ = false;
        }
        return matcher_->correct(estimate, scan);
      };
    }
  }
  sense();
}

void World::sense() {
  wireless_ = observe_wireless(*task_.field, true_pose_, config_.wireless, wireless_rng_);
}

void World::observe_map() {
  const FloorPlan& plan = *task_.plan;
  if (!plan.scene.valid()) return;
  cast_depth_scan(plan.scene, true_pose_, plan.grid.options().floor_z, config_.depth, scan_);
  if (localizer_) est_pose_ = localizer_(est_pose_, scan_);
  map_->insert_scan(est_pose_, scan_, config_.depth.height);
  map_->project_incremental(map_out_);
}

int World::link_state() const {
  return link_at(*task_.field, task_.field->spec().cell_of(true_pose_.position()));
}

Pose2 World::estimated_pose_from_start() const {
  const Pose2& s = task_.start_pose();
  const double dx = est_pose_.x - s.x, dy = est_pose_.y - s.y;
  const double c = std::cos(s.phi), sn = std::sin(s.phi);
  return {c * dx + sn * dy, -sn * dx + c * dy, wrap_angle(est_pose_.phi - s.phi)};
}

double World::euclid_to_target(const Vec2& p) const { return (p - task_.target().position).norm(); }

namespace {
Snapshot snapshot(const World& w, const TaskGeometry& geo) {
  Snapshot s;
  const WirelessField& field = *w.task().field;
  s.pos = w.true_pose().position();
  s.geo = geo.geodesic_at(s.pos);
  const GridIndex g = field.spec().cell_of(s.pos);
  s.link = link_at(field, g);
  if (field.has(g)) {
    const Channel& ch = field.at(g);
    if (s.link != 2 && ch.n_paths > 0) s.aoa = static_cast<double>(ch.paths[0].aoa);
    if (field.ascent().size() == field.spec().size()) s.nu = static_cast<double>(field.snr_ascent(g));
  }
  return s;
}

RewardIngredients ingredients(const World& w, const TaskGeometry& geo, const Snapshot& b,
                              double omega_hat, int primitives, bool collided) {
  RewardIngredients r{};
  const Vec2 p = w.true_pose().position();
  const Vec2 t = w.task().target().position;
  r[kRewDistEuclid] = static_cast<float>((b.pos - t).norm() - (p - t).norm());
  const double g1 = geo.geodesic_at(p);
  r[kRewDistGeodesic] = (std::isfinite(b.geo) && std::isfinite(g1)) ? static_cast<float>(b.geo - g1) : 0.0f;
  const int l1 = w.link_state();
  r[kRewLinkIncrease] = static_cast<float>(std::max(0, l1 - b.link));
  if (!std::isnan(b.aoa)) {
    const double e = angle_diff(omega_hat, b.aoa);
    r[kRewAoaError] = static_cast<float>(e * e);
    r[kRewAoaMask] = 1.0f;
  }
  if (!std::isnan(b.nu)) {
    const double e = angle_diff(omega_hat, b.nu);
    r[kRewAscentError] = static_cast<float>(e * e);
    r[kRewAscentMask] = 1.0f;
  }
  r[kRewSuccess] = w.success() ? 1.0f : 0.0f;
  r[kRewCollision] = collided ? 1.0f : 0.0f;
  r[kRewPrimitives] = static_cast<float>(primitives);
  r[kRewLinkState] = static_cast<float>(l1);
  return r;
}
}  // namespace

// One primitive action: actuation noise, collision rule, odometry, mapping, success.
StepResult World::primitive(Action action) {
  assert(!done());
  const MotionNoise& an = config_.actuation;
  const MotionNoise& on = config_.odometry;
  // Three draws per action from each stream whatever the action, so streams stay aligned.
  const double ef = an.forward * act_rng_.normal(), el = an.lateral * act_rng_.normal(),
               eh = an.heading * act_rng_.normal();
  const double of = on.forward * odo_rng_.normal(), ol = on.lateral * odo_rng_.normal(),
               oh = on.heading * odo_rng_.normal();
  collided_ = false;
  switch (action) {
    case Action::kForward: {
      const double c = std::cos(true_pose_.phi), s = std::sin(true_pose_.phi);
      const double f = config_.steps.forward + ef;
      const Vec2 to(true_pose_.x + c * f - s * el, true_pose_.y + s * f + c * el);
      if (task_.plan->grid.segment_free(true_pose_.position(), to)) {
        true_pose_ = {to.x(), to.y(), wrap_angle(true_pose_.phi + eh)};
        const double ce = std::cos(est_pose_.phi), se = std::sin(est_pose_.phi);
        const double fe = config_.steps.forward + of;
        est_pose_ = {est_pose_.x + ce * fe - se * ol, est_pose_.y + se * fe + ce * ol,
                     wrap_angle(est_pose_.phi + oh)};
      } else {
        // Blocked: the robot stays; its bumper tells it, so the estimate stays too.
        collided_ = true;
      }
      break;
    }
    case Action::kLeft:
    case Action::kRight: {
      const double sign = action == Action::kLeft ? 1.0 : -1.0;
      true_pose_.phi = wrap_angle(true_pose_.phi + sign * config_.steps.turn + eh);
      est_pose_.phi = wrap_angle(est_pose_.phi + sign * config_.steps.turn + oh);
      break;
    }
  }
  ++steps_;
  last_action_ = static_cast<int>(action);
  success_ = euclid_to_target(true_pose_.position()) <= config_.success_radius;
  if (map_) observe_map();  // may correct the estimate (localizer)
  if (record_) {
    true_traj_.push_back(true_pose_);
    est_traj_.push_back(est_pose_);
  }
  if (observer_) observer_(*this);
  StepResult r;
  r.success = success_;
  r.truncated = !success_ && steps_ >= config_.horizon;
  return r;
}

StepResult World::step(Action action) {
  // if/throw rather than require(): its std::string arguments would be built on every step.
  if (done()) throw Error("", "world.step", "episode is over; call reset()");
  const Snapshot b = snapshot(*this, *geometry_);
  double rel = 0.0;
  if (action == Action::kLeft) rel = config_.steps.turn;
  if (action == Action::kRight) rel = -config_.steps.turn;
  const double omega = true_pose_.phi + rel;
  StepResult r = primitive(action);
  last_heading_ = rel;
  sense();
  r.reward = ingredients(*this, *geometry_, b, omega, 1, collided_);
  return r;
}

StepResult World::step_heading(double relative_heading) {
  if (done()) throw Error("", "world.step_heading", "episode is over; call reset()");
  if (!std::isfinite(relative_heading)) throw Error("", "world.step_heading", "heading is not finite");
  ++decisions_;
  const Snapshot b = snapshot(*this, *geometry_);
  const double omega = true_pose_.phi + relative_heading;
  const DecisionExecutor::PrimitiveFn run = [this](Action action) {
    primitive(action);
    return PrimitiveFeedback{est_pose_, collided_, done()};
  };
  std::optional<MapView> view;
  if (map_) view = MapView::from_buffer(map_->spec(), map_out_);
  const DecisionOutcome out = executor_.execute(est_pose_, view ? &*view : nullptr, relative_heading, run);
  last_heading_ = relative_heading;
  sense();
  StepResult r;
  r.success = success_;
  r.truncated = !success_ && steps_ >= config_.horizon;
  r.blocked = out.blocked;
  r.reward = ingredients(*this, *geometry_, b, omega, out.primitives, out.collided);
  r.reward[kRewBlocked] = out.blocked ? 1.0f : 0.0f;
  return r;
}

TargetMarker World::marker() const {
  const FloorPlan& plan = *task_.plan;
  const double floor_z = plan.grid.options().floor_z;
  TargetMarker m;
  m.position = task_.target().position;
  m.z_lo = floor_z;
  m.z_hi = floor_z + plan.spec.tx_height;
  m.radius = config_.camera.marker_radius;
  return m;
}

void World::render(CameraImage& image) const {
  const FloorPlan& plan = *task_.plan;
  render_camera(plan.scene, true_pose_, plan.grid.options().floor_z, marker(), config_.camera, image);
}

std::optional<TargetDetection> World::detect(CameraImage& image) const {
  render(image);
  return detect_target(image, config_.camera);
}

std::optional<TargetDetection> World::detect_fast(CameraImage& image) const {
  const FloorPlan& plan = *task_.plan;
  render_camera_for_detection(plan.scene, true_pose_, plan.grid.options().floor_z, marker(), config_.camera,
                              image, config_.camera.height / 2);
  return detect_target(image, config_.camera);
}

}  // namespace wdt
