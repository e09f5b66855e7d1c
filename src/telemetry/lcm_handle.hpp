#pragma once
/// The LCM instance behind a TelemetryPublisher (internal: LCM stays in src/).
#include <lcm/lcm-cpp.hpp>

#include "wdt/telemetry/publisher.hpp"

namespace wdt::detail {

struct TelemetryLcm {
  explicit TelemetryLcm(const std::string& url) : lcm(url) {}
  lcm::LCM lcm;  ///< owned; subscribers on memq:// must use this same instance
};

}  // namespace wdt::detail
