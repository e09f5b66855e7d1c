#include "wdt/policy/navigator.hpp"

namespace wdt {

std::optional<TargetDetection> RobotView::look() {
  ++frames_;
  return world_->detect(image_);
}

}  // namespace wdt
