#pragma once
/// V-SLAM, the vision baseline: frontier exploration on the OctoMap map; the camera looks every few
/// steps; once the detector sees the target, its position is estimated from the bearing and range
/// (odometry frame) and the local planner goes there, refining the estimate on every new sighting.
/// It uses no wireless input.
#include <optional>

#include "wdt/policy/explorer.hpp"

namespace wdt {

struct VslamOptions {
  int look_every = 4;      ///< primitive actions between camera frames while exploring
  int look_every_goto = 6; ///< while going to a sighted target
};

class VslamNavigator final : public Navigator {
 public:
  explicit VslamNavigator(VslamOptions options = {}) : options_(options) {}
  const std::string& name() const override { return name_; }
  bool needs_map() const override { return true; }
  void reset(const TaskContext& context, RobotView& view) override;
  NavCommand act(RobotView& view) override;
  /// The estimated target position (odometry frame), once seen.
  const std::optional<Vec2>& target_estimate() const { return target_; }

 private:
  std::string name_ = "vslam";
  VslamOptions options_;
  FrontierExplorer explorer_;
  GoalWalker goto_;
  std::optional<Vec2> target_;
  int since_look_ = 1 << 20;
  int spin_left_ = 0;
};

}  // namespace wdt
