#pragma once
/// The oracle: a sanity bound for the benchmark (NPL near 1). It replays a fewest-actions sequence
/// computed on the true floor grid from the start; while actuation noise keeps the true pose on the
/// plan it replays the plan's actions exactly, and once the pose has drifted it tracks the plan's
/// path in closed loop from the true pose: it steers at the path point about 0.5 m ahead of the
/// nearest one (turning while the heading error exceeds half a turn step, else forward).
#include <vector>

#include "wdt/policy/navigator.hpp"

namespace wdt {

class OracleNavigator final : public Navigator {
 public:
  /// truth: the episode's true state (world, task, fewest-actions plan); must outlive the oracle.
  explicit OracleNavigator(GroundTruth truth) : truth_(std::move(truth)) {}
  const std::string& name() const override { return name_; }
  void reset(const TaskContext& context, RobotView& view) override;
  NavCommand act(RobotView& view) override;

 private:
  /// Makes `plan` from pose `from` the plan to follow (noise-free poses and path).
  void follow(std::vector<Action> plan, const Pose2& from, const SimConfig& config);
  std::string name_ = "oracle";
  GroundTruth truth_;
  std::vector<Action> plan_;      ///< fewest-actions sequence from the start
  std::vector<Pose2> poses_;      ///< noise-free pose after each planned action (start first)
  std::vector<Vec2> path_;        ///< distinct positions along the plan
  std::size_t next_ = 0;          ///< next planned action while on the plan
  std::size_t progress_ = 0;      ///< index into path_ of the nearest point so far
  bool on_plan_ = true;
  int blocked_ = 0;               ///< consecutive straight steps found blocked
};

}  // namespace wdt
