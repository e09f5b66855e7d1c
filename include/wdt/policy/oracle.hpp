#pragma once
/// The oracle: follows the true geodesic distance field to the target from the true pose (closed
/// loop, so actuation noise does not throw it off). A sanity bound for the benchmark: NPL near 1.
#include "wdt/policy/navigator.hpp"

namespace wdt {

class OracleNavigator final : public Navigator {
 public:
  const std::string& name() const override { return name_; }
  void reset(const TaskContext& context, RobotView& view) override;
  NavCommand act(RobotView& view) override;

 private:
  /// Any-angle estimate of the geodesic distance at a point: min over the 3 x 3 cells around it
  /// of geodesic(cell) + straight distance to the cell centre, where that segment is free.
  double distance_at(const Vec2& p) const;
  std::string name_ = "oracle";
  TaskContext ctx_;
};

}  // namespace wdt
