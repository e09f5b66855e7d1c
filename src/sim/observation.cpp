#include "wdt/sim/observation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "wdt/core/error.hpp"
#include "wdt/sim/sensors.hpp"

namespace wdt {

static_assert(obs::kSnr + kMaxPaths == kWirelessFeatures, "wireless group: AoA | AoD | SNR");
static_assert(obs::kPosePhi < 3 && obs::kPrevHeading < 2, "pose and prev fields inside their groups");
static_assert(obs::kPrevHeadingCos + 2 == kBearingFeatures, "bearings: AoA | AoD | phi | last heading");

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
  // Bearings from the float features just written, so that they are the unit vectors of exactly
  // the angles the other groups hold.
  const float* w = row(ObsGroup::kWireless);
  float* b = row(ObsGroup::kBearings);
  for (int i = 0; i < kMaxPaths; ++i) {
    const float valid = wireless.mask[static_cast<std::size_t>(i)] > 0.0f ? 1.0f : 0.0f;
    b[obs::kAoaCos + i] = valid * std::cos(w[obs::kAoa + i]);
    b[obs::kAoaSin + i] = valid * std::sin(w[obs::kAoa + i]);
    b[obs::kAodCos + i] = valid * std::cos(w[obs::kAod + i]);
    b[obs::kAodSin + i] = valid * std::sin(w[obs::kAod + i]);
  }
  b[obs::kPhiCos] = std::cos(pose[obs::kPosePhi]);
  b[obs::kPhiCos + 1] = std::sin(pose[obs::kPosePhi]);
  b[obs::kPrevHeadingCos] = std::cos(prev[obs::kPrevHeading]);
  b[obs::kPrevHeadingCos + 1] = std::sin(prev[obs::kPrevHeading]);
}

float heading_of_bin(int k, int bins) {
  require(bins >= 1, "", "heading_bins", "must be >= 1, got " + std::to_string(bins));
  require(k >= 0 && k < bins, "", "heading bin",
          std::to_string(k) + " is outside 0.." + std::to_string(bins - 1));
  return static_cast<float>(wrap_angle(2.0 * kPi * static_cast<double>(k) / static_cast<double>(bins)));
}

}  // namespace wdt
