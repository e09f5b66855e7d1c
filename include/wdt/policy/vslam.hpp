#pragma once
/// V-SLAM, the vision baseline, as Active Neural SLAM explores: a global goal on its own OctoMap
/// map (the frontier cluster with the most unexplored area in view per metre of path,
/// wdt/planning/global_goal.hpp), re-chosen every `global_period` actions or when reached or
/// unreachable, walked by the local planner. The camera looks when the view has changed enough
/// to show something new (new map area since the last frame, a turn, or a timeout), and the robot
/// looks around on the spot at the start and when a room opens up. Once the detector sees the
/// target, its position (odometry frame) comes from the bearing and range, and the local planner
/// goes there, refining the estimate on every re-sighting. It uses no wireless input.
#include <optional>
#include <vector>

#include "wdt/planning/global_goal.hpp"
#include "wdt/policy/explorer.hpp"

namespace wdt {

struct VslamOptions {
  int global_period = 25;          ///< actions between global-goal choices (ANS's global policy)
  double look_new_area = 1.5;      ///< m^2 of newly explored map since the last frame that call for one
  double look_turn = deg2rad(50.0);///< rad turned since the last frame that call for one (camera 79 deg)
  int look_timeout = 16;           ///< actions without a frame at most while exploring
  int look_every_approach = 6;     ///< while going to a sighted target (every 2 within 1.5 m of it)
  int final_approach_steps = 8;    ///< straight-at-the-estimate actions once the planner is done
  int look_around_turns = 36;      ///< a full turn of 10 deg steps ...
  int look_around_every = 6;       ///< ... with a frame every 6 turns (60 deg apart)
  double room_open_area = 4.0;     ///< m^2 newly explored in one action: a room opened up ...
  double look_around_spacing = 3.0;///< ... look around unless one was done within this distance, m
  GlobalGoalOptions global;
};

class VslamNavigator final : public Navigator {
 public:
  explicit VslamNavigator(VslamOptions options = {}) : options_(options) {}
  const std::string& name() const override { return name_; }
  static constexpr bool kNeedsMap = true;  ///< the world builds the OctoMap map every step
  void reset(const TaskContext& context, RobotView& view) override;
  NavCommand act(RobotView& view) override;
  NavMode mode() const override { return mode_; }
  /// The estimated target position (odometry frame), once seen.
  const std::optional<Vec2>& target_estimate() const { return target_; }
  /// Camera frames taken this episode.
  int camera_frames() const { return frames_; }
  /// The current global goal (odometry frame), if any.
  const std::optional<Vec2>& global_goal() const { return goal_; }

 private:
  void sighting(RobotView& view);          ///< one camera frame; updates the target estimate if seen
  void start_look_around(RobotView& view);
  Action explore(RobotView& view);         ///< one action toward the global goal (re-chosen as due)
  std::string name_ = "vslam";
  VslamOptions options_;
  GoalWalker walker_;                      ///< to the global goal, or to the target estimate
  Rng rng_;
  NavMode mode_ = NavMode::kLookAround;
  std::optional<Vec2> target_;
  std::optional<Vec2> goal_;               ///< global goal while exploring
  int goal_age_ = 0;                       ///< actions since the global goal was chosen
  int frames_ = 0;
  int since_look_ = 0;
  double last_look_phi_ = 0.0;             ///< estimated heading at the last frame, rad
  int explored_ = 0;                       ///< explored cells of the map after the last action
  int explored_at_look_ = 0;               ///< ... at the last frame
  int final_steps_ = 0;                    ///< > 0: in the final straight approach
  int spin_left_ = 0;                      ///< turns left in a look-around
  std::vector<Vec2> look_arounds_;         ///< where look-arounds were made (odometry frame)
};

}  // namespace wdt
