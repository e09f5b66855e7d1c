#pragma once
/// Forwards that bumped, remembered where they happened (docs/planning.md, "Bumps").
///
/// The robot's depth fan can show room where the floor is too tight for the robot (a door jamb's
/// corner inside a floor-grid cell that keeps the robot's radius, an obstacle below the fan), so a
/// navigator that decides on the fan alone walks the same forward into the same spot again and
/// again. A bump blocks forwards from near the same spot within a cone around its heading; moving
/// away from the spot forgets it.

#include <vector>

#include "wdt/geometry/types.hpp"
#include "wdt/planning/actions.hpp"

namespace wdt {

class BumpMemory {
 public:
  /// radius: m, how near the bump's estimated position a pose counts as the same spot;
  /// cone: rad, half-angle around the bumped heading within which forwards stay blocked.
  BumpMemory(double radius, double cone) : radius_(radius), cone_(cone) {}
  /// The navigators' setting: the same spot is within half a forward step, the cone 30 deg.
  static BumpMemory for_steps(const ActionSteps& steps) { return BumpMemory(0.5 * steps.forward, deg2rad(30.0)); }

  void clear() { bumps_.clear(); }
  /// A forward from `pose` (estimated) bumped.
  void add(const Pose2& pose) { bumps_.push_back(pose); }
  /// Forgets the bumps farther than radius from the pose's position.
  void forget_far_from(const Pose2& pose);
  /// A forward from `pose` would repeat a remembered bump (near it and within its cone).
  bool blocks(const Pose2& pose) const;
  std::size_t size() const { return bumps_.size(); }

 private:
  double radius_;
  double cone_;
  std::vector<Pose2> bumps_;
};

}  // namespace wdt
