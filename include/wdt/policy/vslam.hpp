#pragma once
/// V-SLAM, the vision baseline: frontier exploration on the OctoMap map; the camera looks every few
/// steps; once the detector sees the target, its position is estimated from the bearing and range
/// (odometry frame) and the local planner goes there, refining the estimate on every new sighting.
/// It uses no wireless input.
#include <optional>

#include "wdt/policy/explorer.hpp"

namespace wdt {

struct VslamOptions {
  int look_every = 8;      ///< primitive actions between camera frames while exploring (also
                           ///< after every 30 deg of turning since the last frame)
  int look_every_goto = 8; ///< while going to a sighted target (every 2 within 1.5 m of it)
};

class VslamNavigator final : public Navigator {
 public:
  explicit VslamNavigator(VslamOptions options = {}) : options_(options) {}
  const std::string& name() const override { return name_; }
  static constexpr bool kNeedsMap = true;  ///< the world builds the OctoMap map every step
  void reset(const TaskContext& context, RobotView& view) override;
  NavCommand act(RobotView& view) override;
  /// The estimated target position (odometry frame), once seen.
  const std::optional<Vec2>& target_estimate() const { return target_; }

 private:
  void sighting(RobotView& view);  ///< one camera frame; updates the target estimate if seen
  std::string name_ = "vslam";
  VslamOptions options_;
  FrontierExplorer explorer_;
  GoalWalker goto_;
  std::optional<Vec2> target_;
  int since_look_ = 0;
  double last_look_phi_ = 0.0;  ///< estimated heading at the last frame, rad
  int spin_left_ = 0;
};

}  // namespace wdt
