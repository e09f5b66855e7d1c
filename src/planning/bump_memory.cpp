#include "wdt/planning/bump_memory.hpp"

#include <algorithm>
#include <cmath>

namespace wdt {

void BumpMemory::forget_far_from(const Pose2& pose) {
  std::erase_if(bumps_, [&](const Pose2& b) { return (b.position() - pose.position()).norm() > radius_; });
}

bool BumpMemory::blocks(const Pose2& pose) const {
  return std::any_of(bumps_.begin(), bumps_.end(), [&](const Pose2& b) {
    return (b.position() - pose.position()).norm() <= radius_ && std::abs(angle_diff(pose.phi, b.phi)) < cone_;
  });
}

}  // namespace wdt
