#pragma once
/// Navigators: one interface, reset -> act -> command, for the oracle, WAN, V-SLAM
/// and learned policies. A navigator sees the robot only through a RobotView: its own senses
/// (noisy wireless paths, odometry estimate, collision flag, its own map, the camera on request)
/// and what it commanded. The true state (pose, floor plan, target, geodesic field) travels in a
/// separate type, GroundTruth, which only the oracle (a sanity bound) takes, in its constructor;
/// the others are built without one and the view hands out no world, so their code has no
/// reference to the true state to use (navigator_test checks both by static_assert).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wdt/planning/actions.hpp"
#include "wdt/sim/task.hpp"
#include "wdt/sim/world.hpp"

namespace wdt {

/// Non-owning view of a world restricted to what the robot senses and did. It holds the world
/// privately and hands out no reference to it.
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
  /// What the robot commanded last: primitive action (obs::kNoAction before the first) and
  /// decision heading (rad, 0 if none).
  int last_action() const { return world_->last_action(); }
  double last_heading() const { return world_->last_heading(); }
  const SimConfig& config() const { return world_->config(); }
  /// The robot's own 2 x M x M map (mapping on), odometry frame; null when mapping is off.
  const float* map() const { return world_->map_data(); }
  const OccupancyMap* occupancy_map() const { return world_->occupancy_map(); }
  /// The last depth fan (mapping on).
  const DepthScan& depth_scan() const { return world_->depth_scan(); }
  /// The robot localizes itself (World::set_localizer): from the next primitive action on, the
  /// localizer corrects the estimate before each depth fan enters the map.
  void set_localizer(World::Localizer localizer) { world_->set_localizer(std::move(localizer)); }
  /// Renders the camera and runs the detector (costly: only navigators that use vision call it).
  std::optional<TargetDetection> look();
  int camera_frames() const { return frames_; }
  /// The image of the last look(): World::detect_fast draws only the target's columns and the
  /// middle row (its per-pixel range tells how far the camera saw along each column).
  const CameraImage& last_image() const { return image_; }

 private:
  World* world_;
  CameraImage image_;
  int frames_ = 0;
};

/// The true state of one episode, for the oracle alone: the world (true pose included), the task
/// (true floor plan and target), its geodesic field and, when the runner computed one, a
/// fewest-actions sequence from the start (null: the oracle plans itself).
class GroundTruth {
 public:
  GroundTruth(const World& world, const Task& task, std::shared_ptr<const TaskGeometry> geometry = nullptr,
              std::shared_ptr<const std::vector<Action>> fewest_plan = nullptr)
      : world_(&world), task_(&task), geometry_(std::move(geometry)), fewest_plan_(std::move(fewest_plan)) {}
  const World& world() const { return *world_; }
  const Task& task() const { return *task_; }
  const std::shared_ptr<const TaskGeometry>& geometry() const { return geometry_; }
  const std::shared_ptr<const std::vector<Action>>& fewest_plan() const { return fewest_plan_; }

 private:
  const World* world_;
  const Task* task_;
  std::shared_ptr<const TaskGeometry> geometry_;
  std::shared_ptr<const std::vector<Action>> fewest_plan_;
};

/// What a navigator asks the world to do next.
struct NavCommand {
  enum class Kind { kPrimitive, kHeading } kind = Kind::kPrimitive;
  Action action = Action::kForward;  ///< kPrimitive
  double heading = 0.0;              ///< kHeading: rad relative to the estimated heading, CCW positive
  static NavCommand primitive(Action a) { return {Kind::kPrimitive, a, 0.0}; }
  static NavCommand toward(double relative_heading) { return {Kind::kHeading, Action::kForward, relative_heading}; }
};

/// What a navigator is doing with the command it returned last (episode anatomy, the explain tool).
enum class NavMode : std::uint8_t { kPolicy = 0, kFollowAoa, kExplore, kEscape, kApproach, kTrack, kLookAround };

/// What every navigator may know at an episode's start: the episode's seed (for its own random
/// choices), derived from (method, map, target, seed): a stream of its own, apart from the world's
/// noise, which depends on (map, target, seed) only. Nothing of the true state.
struct TaskContext {
  std::uint64_t seed = 0;
};

/// A navigator needs no map unless its class says `static constexpr bool kNeedsMap = true;` (the
/// world is built, with or without mapping, before the navigator that may read its truth).
class Navigator {
 public:
  virtual ~Navigator() = default;
  /// Method name as in the tables ("oracle", "wan", "vslam", "pirl", ...).
  virtual const std::string& name() const = 0;
  /// Starts an episode (the world has been reset).
  virtual void reset(const TaskContext& context, RobotView& view) = 0;
  /// Next command. Called until the episode ends.
  virtual NavCommand act(RobotView& view) = 0;
  /// The mode of the command last returned by act() (a navigator without modes: kPolicy).
  virtual NavMode mode() const { return NavMode::kPolicy; }
  /// Times this episode the navigator threw its plan away and planned anew (0 if it never plans).
  virtual int replans() const { return 0; }
};

}  // namespace wdt
