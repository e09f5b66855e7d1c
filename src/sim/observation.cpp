#include "wdt/sim/observation.hpp"

#include <algorithm>
#include <string>

#include "wdt/core/error.hpp"
#include "wdt/sim/sensors.hpp"

namespace wdt {

static_assert(obs::kSnr + kMaxPaths == kWirelessFeatures, "wireless group: AoA | AoD | SNR");
static_assert(obs::kPosePhi < 3 && obs::kPrevHeading < 2, "pose and prev fields inside their groups");

void write_observation(const WirelessObservation& wireless, const Pose2& estimate_from_start, int last_action,
                       double last_heading, const ObservationRow& out) {
  auto row = [&out](ObsGroup g) { return out[static_cast<std::size_t>(g)]; };
  std::copy(wireless.features.begin(), wireless.features.end(), row(ObsGroup::kWireless));
  std::copy(wireless.mask.begin(), wireless.mask.end(), row(ObsGroup::kMask));
  row(ObsGroup::kTotalSnr)[0] = wireless.total_snr_db;
  float* pose = row(ObsGroup::kPose);
  pose[obs::kPoseX] = static_cast<float>(estimate_from_start.x);
  pose[obs::kPoseY] = static_cast<float>(estimate_from_start.y);
  pose[obs::kPosePhi] = static_cast<float>(estimate_from_start.phi);
  float* prev = row(ObsGroup::kPrev);
  prev[obs::kPrevAction] = static_cast<float>(last_action);
  prev[obs::kPrevHeading] = static_cast<float>(last_heading);
}

float heading_of_bin(int k, int bins) {
  require(bins >= 1, "", "heading_bins", "must be >= 1, got " + std::to_string(bins));
  require(k >= 0 && k < bins, "", "heading bin",
          std::to_string(k) + " is outside 0.." + std::to_string(bins - 1));
  return static_cast<float>(wrap_angle(2.0 * kPi * static_cast<double>(k) / static_cast<double>(bins)));
}

}  // namespace wdt
