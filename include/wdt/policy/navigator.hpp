#pragma once
/// Navigators: one interface, reset -> act -> command, for the oracle, WAN, V-SLAM
/// and learned policies. A navigator sees the robot only through a RobotView: its own senses
/// (noisy wireless paths, odometry estimate, collision flag, its own map, the camera on request).
/// Only the oracle, a sanity bound, reads the true state (RobotView::privileged()).
#include <memory>
#include <optional>
#include <string>

#include "wdt/planning/actions.hpp"
#include "wdt/sim/task.hpp"
#include "wdt/sim/world.hpp"

namespace wdt {

/// Non-owning view of a world restricted to what the robot senses.
class RobotView {
 public:
  explicit RobotView(World& world) : world_(&world) {}
  const WirelessObservation& wireless() const { return world_->wireless(); }
  /// Odometry estimate (world frame as the robot believes it).
  const Pose2& estimated_pose() const { return world_->estimated_pose(); }
  /// Estimate relative to the start, in the start pose's frame.
  Pose2 estimated_pose_from_start() const { return world_->estimated_pose_from_start(); }
  /// The last forward move was blocked (the robot's motion sensors notice).
  bool collided() const { return world_->collided(); }
  int steps() const { return world_->steps(); }
  const SimConfig& config() const { return world_->config(); }
  /// The robot's own 2 x M x M map (mapping on), odometry frame; null when mapping is off.
  const float* map() const { return world_->map_data(); }
  const OccupancyMap* occupancy_map() const { return world_->occupancy_map(); }
  /// Renders the camera and runs the detector (costly: only navigators that use vision call it).
  std::optional<TargetDetection> look();
  int camera_frames() const { return frames_; }
  /// The whole world, true state included. Only for the oracle.
  const World& privileged() const { return *world_; }

 private:
  World* world_;
  CameraImage image_;
  int frames_ = 0;
};

/// What a navigator asks the world to do next.
struct NavCommand {
  enum class Kind { kPrimitive, kHeading } kind = Kind::kPrimitive;
  Action action = Action::kForward;  ///< kPrimitive
  double heading = 0.0;              ///< kHeading: rad relative to the estimated heading, CCW positive
  static NavCommand primitive(Action a) { return {Kind::kPrimitive, a, 0.0}; }
  static NavCommand toward(double relative_heading) { return {Kind::kHeading, Action::kForward, relative_heading}; }
};

/// Per-task data a navigator may use at reset. Privileged parts are for the oracle only.
struct TaskContext {
  const Task* task = nullptr;
  std::shared_ptr<const TaskGeometry> geometry;  ///< geodesic field to the target (privileged)
  /// A fewest-actions sequence from the start (privileged; null: the oracle plans itself).
  std::shared_ptr<const std::vector<Action>> fewest_plan;
};

class Navigator {
 public:
  virtual ~Navigator() = default;
  /// Method name as in the tables ("oracle", "wan", "vslam", "pirl", ...).
  virtual const std::string& name() const = 0;
  /// True if the navigator needs the world to build the OctoMap map every step.
  virtual bool needs_map() const { return false; }
  /// Starts an episode (the world has been reset).
  virtual void reset(const TaskContext& context, RobotView& view) = 0;
  /// Next command. Called until the episode ends.
  virtual NavCommand act(RobotView& view) = 0;
};

}  // namespace wdt
