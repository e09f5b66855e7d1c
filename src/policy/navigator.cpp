#include "wdt/policy/navigator.hpp"

namespace wdt {

std::optional<TargetDetection> RobotView::look() {
  ++frames_;
  return world_->detect_fast(image_);
}

}  // namespace wdt
