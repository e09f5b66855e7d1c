#pragma once
/// One episode of the robot in the twin (docs/simulator.md): true pose, noisy actuation, odometry,
/// sensors, success and horizon, and the per-step reward ingredients. Mutable; one per thread.
/// Frames: the true pose is in the world frame; the odometry frame is the world frame as the robot
/// believes it (its estimate starts at the task's known start pose and then drifts).
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "wdt/core/rng.hpp"
#include "wdt/mapping/depth_scan.hpp"
#include "wdt/mapping/occupancy_map.hpp"
#include "wdt/mapping/scan_matcher.hpp"
#include "wdt/planning/actions.hpp"
#include "wdt/sim/config.hpp"
#include "wdt/sim/decision_executor.hpp"
#include "wdt/sim/observation.hpp"
#include "wdt/sim/sensors.hpp"
#include "wdt/sim/task.hpp"

namespace wdt {

/// Reward ingredients of one step: the columns of wdt/sim/observation.hpp (RewardColumn).
/// Their angles are world azimuths from the noise-free twin at the true cell at t: Omega_rx_1,t is
/// the strongest path's AoA, nu_t the field's snr_ascent. Omega_hat (world) is, for a decision
/// step, true heading at t + the chosen relative heading; for F the heading moved along (true
/// heading at t); for L / R the commanded heading after the turn (true heading at t +- turn).
using RewardIngredients = std::array<float, kRewardColumns>;

/// Result of one primitive or decision step.
struct StepResult {
  RewardIngredients reward{};
  bool success = false;     ///< terminated: within success_radius
  bool truncated = false;   ///< horizon reached without success
  bool blocked = false;     ///< decision step: the heading was blocked on the robot's map (kRewBlocked)
  bool done() const { return success || truncated; }
};

class World {
 public:
  /// Validates the config (throws Error).
  explicit World(const SimConfig& config = {});
  // Not copyable or movable: the built-in localizer refers to this world.
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Starts an episode: pose at the plan's start, streams seeded from the task, map emptied,
  /// wireless observed. geometry may be null (computed here, once per call). Throws Error on a
  /// bad task.
  void reset(const Task& task, std::shared_ptr<const TaskGeometry> geometry = nullptr);

  /// One primitive action with actuation noise, collision, odometry, mapping (if on), success and
  /// horizon checks; the wireless observation is refreshed. Asserts !done().
  StepResult step(Action action);
  /// Decision step: a heading relative to the robot's estimated heading (rad, CCW positive),
  /// executed by the DecisionExecutor (wdt/sim/decision_executor.hpp; the vector environment and
  /// the benchmark's navigators share it). Mapping on: the subgoal subgoal_distance along the
  /// heading is shortened to the farthest point whose straight line is free on the robot's own map
  /// and walked by the A* local planner (a collision with what the map did not hold yet is reported
  /// to it); a heading with under one forward step of free line is blocked (StepResult::blocked)
  /// and answered by one turn toward it, never walked into. Mapping off: straight line (turn
  /// toward the subgoal while the heading error exceeds steps.turn/2, else forward; reached within
  /// steps.forward/2; the first collision ends it). Either way >= 1 primitive action, at most
  /// decision_max_primitives, and success or the horizon end it.
  StepResult step_heading(double relative_heading);

  // --- state ---------------------------------------------------------------------------------
  const Task& task() const { return task_; }
  const SimConfig& config() const { return config_; }
  const Pose2& true_pose() const { return true_pose_; }
  /// The robot's own pose estimate, odometry frame.
  const Pose2& estimated_pose() const { return est_pose_; }
  /// Estimated pose relative to the start, in the start pose's frame (x ahead, y left, phi wrapped).
  Pose2 estimated_pose_from_start() const;
  int steps() const { return steps_; }            ///< primitive actions taken this episode
  bool success() const { return success_; }
  bool done() const { return success_ || steps_ >= config_.horizon; }
  bool collided() const { return collided_; }     ///< the last primitive forward was blocked
  const WirelessObservation& wireless() const { return wireless_; }
  /// True link state at the true cell (0, 1, 2; outage or untraced reads 2).
  int link_state() const;
  /// Last primitive action (-1 before the first) and the last decision heading (rad, 0 if none).
  int last_action() const { return last_action_; }
  double last_heading() const { return last_heading_; }
  /// True and estimated positions after every primitive action, the start included.
  const std::vector<Pose2>& true_trajectory() const { return true_traj_; }
  const std::vector<Pose2>& estimated_trajectory() const { return est_traj_; }
  /// Keep the trajectories (default off: the vector environment does not need them).
  void set_record_trajectory(bool on) { record_ = on; }
  /// Decision steps (step_heading calls) this episode.
  int decisions() const { return decisions_; }
  /// Called after every primitive action, those inside a decision step included, with the world
  /// in its new state (last_action(), collided(), true_pose(), link_state(); wireless() is only
  /// refreshed when the step ends). For the runner's episode anatomy and the explain tool.
  void set_primitive_observer(std::function<void(const World&)> observer) { observer_ = std::move(observer); }

  // --- map (mapping on) ---------------------------------------------------------------------
  /// The OctoMap map (null if mapping is off).
  const OccupancyMap* occupancy_map() const { return map_.get(); }
  /// The projected 2 x M x M map (layout of OccupancyMap::project), kept up to date every step.
  /// By default the world owns it; set_map_buffer points it at caller memory (2 M M floats that
  /// outlive the world's use of them); the next reset() clears it.
  const float* map_data() const { return map_out_; }
  void set_map_buffer(float* buffer);
  /// The last depth fan (mapping on).
  const DepthScan& depth_scan() const { return scan_; }
  /// Localization (the robot's own, e.g. scan matching): called with the odometry estimate and
  /// the new depth fan after every primitive action (mapping on), before the fan enters the map;
  /// its result replaces the estimate. reset() installs the world's own scan matcher
  /// (SimConfig::localize) or none (dead reckoning); this replaces it until the next reset().
  using Localizer = std::function<Pose2(const Pose2& estimate, const DepthScan& scan)>;
  void set_localizer(Localizer localizer) { localizer_ = std::move(localizer); }

  // --- camera (on request) ------------------------------------------------------------------
  /// Renders the camera at the true pose (with the target marker) into image.
  void render(CameraImage& image) const;
  /// Renders and detects the target (bearing relative to the true heading).
  std::optional<TargetDetection> detect(CameraImage& image) const;
  /// The same detection from render_camera_for_detection (the navigators' look): only the
  /// marker's columns and the middle row (the horizontal one: how far the view reaches) are drawn.
  std::optional<TargetDetection> detect_fast(CameraImage& image) const;

 private:
  StepResult primitive(Action action);
  TargetMarker marker() const;  ///< the target's magenta cylinder in the world
  void sense();
  void observe_map();
  double euclid_to_target(const Vec2& p) const;

  SimConfig config_;
  Task task_;
  std::shared_ptr<const TaskGeometry> geometry_;
  Rng act_rng_, odo_rng_, wireless_rng_;
  Pose2 true_pose_, est_pose_;
  int steps_ = 0, decisions_ = 0;
  bool success_ = false, collided_ = false, record_ = false;
  int last_action_ = -1;
  double last_heading_ = 0.0;
  WirelessObservation wireless_;
  std::vector<Pose2> true_traj_, est_traj_;
  std::unique_ptr<OccupancyMap> map_;
  std::vector<float> own_map_;
  float* map_out_ = nullptr;
  DepthScan scan_;
  DecisionExecutor executor_;
  std::function<void(const World&)> observer_;
  Localizer localizer_;
  /// SimConfig::localize: the built-in localizer's matcher. It is anchored on the first fan of the
  /// episode when first used, so a navigator that installs its own pays nothing for it.
  std::unique_ptr<ScanMatcher> matcher_;
  DepthScan anchor_scan_;
  Pose2 anchor_pose_;
  bool anchor_pending_ = false;
};

}  // namespace wdt
